#pragma once
// The one convention for the files tests compare against (tests/reproduce_golden/*.md, screenshots/*.png, the
// generated pages under docs/): SNAKESIM_UPDATE_GOLDEN=1 makes each such test rewrite its file instead of
// comparing, say which file it wrote, and report itself SKIPPED (it compared nothing), so ctest's summary
// lists what was rewritten. Review the diff before committing (docs/contributing.md, "Goldens").
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace snakesim::test {

inline bool UpdatingGolden() {
  const char* u = std::getenv("SNAKESIM_UPDATE_GOLDEN");
  return u && std::string(u) == "1";
}

// The variable the screenshot tests read before there was one convention: refused, so that a reference
// is never left unwritten by a command that looks as if it worked.
inline void RefuseOldUpdateVariable() {
  if (std::getenv("SNAKESIM_UPDATE_SCREENSHOTS"))
    GTEST_FAIL() << "SNAKESIM_UPDATE_SCREENSHOTS is no longer read: SNAKESIM_UPDATE_GOLDEN=1 rewrites the "
                    "screenshot references (docs/contributing.md)";
}

}  // namespace snakesim::test
