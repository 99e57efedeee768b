#pragma once
// Where the window's exports (Ctrl+E) and screenshots (F12) go: one folder, $XDG_DATA_HOME/snakesim/ (an
// absolute XDG_DATA_HOME, as the XDG base directory specification asks) or ~/.local/share/snakesim/, in
// names stamped with the local time that never overwrite: a second one within the same second gets -2, -3 …
#include <ctime>
#include <string>

namespace snakesim {

// The default folder, absolute; "" when neither XDG_DATA_HOME nor HOME says where.
std::string DefaultOutputDir();

// Local time as 20261217-214012.
std::string TimeStamp(std::time_t t);

// The absolute path dir/prefix-STAMP + ext (ext: ".png", or "" for a folder) that does not exist yet:
// with -2, -3 … before ext when the plain name is taken.
std::string UniqueOutputPath(const std::string& dir, const std::string& prefix, const std::string& ext,
                             std::time_t now);

}  // namespace snakesim
