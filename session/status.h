#pragma once
// The banners over the viewport, as text (DrawStatus draws them; tests read them): divergence, paused,
// "cannot keep up", and the latest message for a few seconds.
#include <string>
#include <vector>

#include "session/front_end.h"
#include "session/session.h"

namespace snakesim {

enum class BannerKind { kError, kPaused, kLagging, kMessage };

struct Banner {
  BannerKind kind;
  std::string text;
};

// The machine cannot step the run at the requested speed (smoothed over ~0.5 s of frames).
inline bool Lagging(const FrontEnd& ui) { return ui.run.playing && ui.run.lagging > 0.3; }

std::vector<Banner> StatusBanners(const FrontEnd& ui, const Session& s);

}  // namespace snakesim
