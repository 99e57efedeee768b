#include "session/status.h"

#include <fmt/format.h>

namespace snakesim {

std::vector<Banner> StatusBanners(const FrontEnd& ui, const Session& s) {
  std::vector<Banner> out;
  if (s.sim().diverged())
    out.push_back({BannerKind::kError, "Simulation diverged: " + s.sim().divergence_message() +
                                           ". Paused: R resets, or change the parameters."});
  else if (!ui.run.playing)
    out.push_back({BannerKind::kPaused, "paused  (Space plays, N steps)"});
  if (Lagging(ui))
    out.push_back({BannerKind::kLagging,
                   fmt::format("cannot keep up: running at {:.2f}x instead of the requested {:.2f}x",
                               ui.run.rtf, ui.run.speed)});
  // The latest message, unless it is the divergence the red banner already says.
  if (!ui.messages.empty() && ui.wall_time - ui.messages.back().wall_time < 4. &&
      !(s.sim().diverged() && ui.messages.back().text.rfind("simulation diverged", 0) == 0))
    out.push_back(
        {ui.messages.back().error ? BannerKind::kError : BannerKind::kMessage, ui.messages.back().text});
  return out;
}

}  // namespace snakesim
