#include "session/requests.h"

#include <fmt/format.h>

#include "session/session.h"

namespace snakesim {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

std::string Apply(Session& s, const Request& r) {
  return std::visit(
      Overloaded{
          [&](const SetJointFailed& q) {
            s.set_joint_failed(q.joint, q.failed);
            return std::string();
          },
          [&](const ToggleJoint& q) {
            s.toggle_joint(q.joint);
            return fmt::format("joint {} {}", q.joint + 1, s.joint_failed(q.joint) ? "failed" : "repaired");
          },
          [&](const ScheduleFailure& q) {
            s.schedule().push_back({q.joint, q.at, q.fail, false});
            return fmt::format("joint {} will be {} at t = {:.2f} s", q.joint + 1,
                               q.fail ? "failed" : "repaired", q.at);
          },
          [&](const CancelScheduled& q) {
            auto& v = s.schedule();
            if (q.index >= 0 && q.index < static_cast<int>(v.size())) v.erase(v.begin() + q.index);
            return std::string();
          },
          [&](const SetGains& q) {
            s.set_gains(q.gains);
            return std::string();
          },
          [&](const ResetRun&) {
            s.reset();
            return std::string("reset to t = 0");
          },
          [&](const RebuildRun& q) {
            const std::string err = ValidateScenario(q.scenario);
            if (!err.empty()) return "not applied: " + err;
            s.rebuild(q.scenario);
            return fmt::format("scenario '{}' rebuilt: run reset", q.scenario.name);
          },
          [&](const StepOnce&) {
            s.step();
            return std::string();
          },
          [&](const UseOperator& q) {
            s.use_operator(q.command);
            return std::string("operator reference, restarted at the head");
          },
          [&](const UseScripted& q) {
            s.use_scripted(q.source);
            return fmt::format("scripted reference '{}', restarted at the head", s.sources()[q.source].label);
          },
          [&](const SetOperatorCommand& q) {
            s.set_operator_command(q.command);
            return std::string();
          },
          [&](const SetTarget& q) {
            if (!s.operator_reference()) s.use_operator(s.operator_command());
            s.operator_reference()->set_target(q.point);
            return std::string();
          },
          [&](const ClearTarget&) {
            if (s.operator_reference()) s.set_operator_command(s.operator_command());
            return std::string();
          },
          [&](const ExportSession& q) {
            std::string tp, mp;
            const std::string err = s.export_to(q.dir, q.trace, &tp, &mp);
            if (!err.empty()) return "export failed: " + err;
            if (tp.empty()) return fmt::format("exported {} (no trace)", mp);
            return fmt::format("exported {} and {} ({} rows)", tp, mp, s.rows());
          },
      },
      r);
}

}  // namespace

std::vector<std::string> ApplyRequests(Session& session, RequestQueue& queue) {
  std::vector<std::string> messages;
  for (const Request& r : queue.items) {
    std::string m = Apply(session, r);
    if (!m.empty()) messages.push_back(std::move(m));
  }
  queue.items.clear();
  return messages;
}

}  // namespace snakesim
