#include "prehend/engine/body_parameters.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "prehend/engine/error.h"

namespace prehend {
namespace {

namespace fs = std::filesystem;

// A throwaway asset folder holding copies of the real files with one line changed.
class BodyParametersFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("prehend_params_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "body");
    for (const char* f : {"range_of_motion.csv", "anthropometry.csv"})
      fs::copy_file(fs::path(asset_dir()) / "body" / f, dir_ / "body" / f, fs::copy_options::overwrite_existing);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void append(const char* file, const std::string& line) {
    std::ofstream(dir_ / "body" / file, std::ios::app) << line << "\n";
  }
  int line_count(const char* file) {
    std::ifstream in(dir_ / "body" / file);
    int n = 0;
    for (std::string l; std::getline(in, l);) ++n;
    return n;
  }
  std::string error_of() {
    try {
      (void)load_body_parameters(dir_.string());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST(BodyParameters, EveryRangeAndProportionNamesItsSource) {
  const BodyParameters& p = default_body_parameters();
  EXPECT_GE(p.ranges.size(), 40u);
  for (const auto& [key, r] : p.ranges) {
    EXPECT_FALSE(r.source.empty()) << key;
    EXPECT_LE(r.min, 0.0) << key;
    EXPECT_GE(r.max, 0.0) << key;
  }
  for (const auto& [key, q] : p.proportions) EXPECT_FALSE(q.source.empty()) << key;
  EXPECT_EQ(p.range("elbow.flexion").source, "AAOS1965");
  EXPECT_EQ(p.proportion("index_proximal").source, "BAG1992");
}

TEST_F(BodyParametersFiles, ReportsFileAndLineOfABadNumber) {
  append("range_of_motion.csv", "wrist.flexion, -70, lots, AAOS1965, bad");
  const std::string e = error_of();
  EXPECT_NE(e.find("range_of_motion.csv:" + std::to_string(line_count("range_of_motion.csv"))), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number for max_deg, got 'lots'"), std::string::npos) << e;
}

TEST_F(BodyParametersFiles, ReportsADuplicateDof) {
  append("range_of_motion.csv", "elbow.flexion, 0, 140, AAOS1965, again");
  EXPECT_NE(error_of().find("duplicate DOF 'elbow.flexion'"), std::string::npos);
}

TEST_F(BodyParametersFiles, ReportsAProportionOfUnknownBase) {
  append("anthropometry.csv", "thumb_width, 0.2, X, model");
  const std::string e = error_of();
  EXPECT_NE(e.find("anthropometry.csv:" + std::to_string(line_count("anthropometry.csv"))), std::string::npos) << e;
  EXPECT_NE(e.find("'of' must be S (stature), L (hand length) or B (hand breadth), got 'X'"), std::string::npos) << e;
}

TEST_F(BodyParametersFiles, ReportsAMissingFile) {
  fs::remove(dir_ / "body" / "anthropometry.csv");
  EXPECT_NE(error_of().find("anthropometry.csv: cannot open the file"), std::string::npos);
}

}  // namespace
}  // namespace prehend
