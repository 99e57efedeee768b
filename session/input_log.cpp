#include "session/input_log.h"

#include <variant>

namespace snakesim {

bool InputLog::IsRecordedInput(const Request& r) {
  return !(std::holds_alternative<ExportSession>(r) || std::holds_alternative<StepOnce>(r) ||
           std::holds_alternative<ResetRun>(r) || std::holds_alternative<RebuildRun>(r) ||
           std::holds_alternative<ResumeFrom>(r) || std::holds_alternative<CancelResume>(r) || std::holds_alternative<SetRecordCap>(r) || std::holds_alternative<SaveScenario>(r));
}

}  // namespace snakesim
