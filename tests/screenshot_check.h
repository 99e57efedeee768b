#pragma once
// The screenshot comparison shared by the screenshot and script tests (see tests/test_ui_screenshots.cpp
// for the tolerance and how to regenerate the references).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "tests/golden.h"
#include "ui/headless/image.h"

namespace snakesim::ui::testing {

constexpr int kThreshold = 24;          // per-channel difference that makes a pixel differ (of 255)
constexpr double kMaxFraction = 0.005;  // differing pixels allowed

// Compares im with screenshots/NAME.png; prints the difference; on failure writes BUILD/screenshots/
// NAME.new.png and NAME.diff.png. With SNAKESIM_UPDATE_GOLDEN=1 it writes the reference instead and skips
// (tests/golden.h).
inline void ExpectMatchesReference(const std::string& name, const Image& im) {
  test::RefuseOldUpdateVariable();
  ASSERT_FALSE(im.empty()) << name << ": nothing rendered";
  const std::string ref_path = std::string(SNAKESIM_SOURCE_DIR) + "/screenshots/" + name + ".png";
  const std::string out_dir = std::string(SNAKESIM_BINARY_DIR) + "/screenshots";
  std::filesystem::create_directories(out_dir);
  if (test::UpdatingGolden()) {
    ASSERT_EQ(SavePng(ref_path, im), "");
    GTEST_SKIP() << "rewrote " << ref_path;
  }
  const Image ref = LoadPng(ref_path);
  if (ref.empty()) {
    SavePng(out_dir + "/" + name + ".new.png", im);
    FAIL() << "no reference " << ref_path << " (the new image is " << out_dir << "/" << name
           << ".new.png; SNAKESIM_UPDATE_GOLDEN=1 writes the references)";
  }
  const ImageDiff d = CompareImages(ref, im, kThreshold);
  ASSERT_TRUE(d.same_size) << name << ": reference " << ref.width << "x" << ref.height << ", rendered "
                           << im.width << "x" << im.height;
  std::cout << "[ screenshot ] " << name << ": " << d.differing << " pixels (" << 100. * d.fraction
            << " %) differ by more than " << kThreshold << "; largest channel difference " << d.max_delta
            << "; allowed " << 100. * kMaxFraction << " %\n";
  if (d.fraction > kMaxFraction) {
    SavePng(out_dir + "/" + name + ".new.png", im);
    SavePng(out_dir + "/" + name + ".diff.png", d.diff);
    ADD_FAILURE() << name << ": " << 100. * d.fraction << " % of the pixels differ (allowed "
                  << 100. * kMaxFraction << " %); see " << out_dir << "/" << name << ".new.png and .diff.png";
  }
}

}  // namespace snakesim::ui::testing
