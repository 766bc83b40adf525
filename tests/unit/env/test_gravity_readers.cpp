// Gravity file readers against the files themselves: header values and spot coefficients are the
// literal text of /work/shared/data/gravity (copied here by hand), bad files must be rejected with
// the offending line and key, and the embedded EGM96 table must equal the published file.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "sk/core/error.hpp"
#include "sk/env/gravity_model.hpp"

namespace sk {
namespace {

std::string data(const std::string& name) {
  return std::string(SK_SHARED_DATA_DIR) + "/gravity/" + name;
}

// A scratch file in the test temp directory (process id in the name: several builds may run the
// suite at once), removed when the test ends.
class ScratchFile {
 public:
  ScratchFile(const std::string& name, const std::string& content, bool gzip = false)
      : path_(testing::TempDir() + "sk_gravity_" + std::to_string(::getpid()) + "_" + name) {
    if (gzip) {
      gzFile f = gzopen(path_.c_str(), "wb");
      gzwrite(f, content.data(), static_cast<unsigned>(content.size()));
      gzclose(f);
    } else {
      std::ofstream(path_) << content;
    }
  }
  ~ScratchFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Expects an InputError naming `line` and `key`.
void expect_rejected(const std::string& path, int line, const std::string& key) {
  try {
    read_gravity_model(path);
    ADD_FAILURE() << path << " was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(":" + std::to_string(line)), std::string::npos);
  }
}

TEST(GravityReaders, GmatCofJgm3Gzip) {
  const GravityModel m = read_gravity_model(data("JGM3.cof.gz"));
  EXPECT_EQ(m.name, "JGM3");
  EXPECT_EQ(m.max_degree, 70);
  EXPECT_EQ(m.max_order, 70);
  EXPECT_EQ(m.gm, 3.98600441500000e+14);  // POTFIELD record
  EXPECT_EQ(m.radius, 6.37813630000000e+06);
  EXPECT_EQ(m.tide_system, "unknown");
  EXPECT_EQ(m.c(0, 0), 1.0);
  EXPECT_EQ(m.c(2, 0), -4.84165374886470e-04);
  EXPECT_EQ(m.s(2, 0), 0.0);
  // Touching C and S columns: "2.43926074865630e-06-1.40026639758800e-06"
  EXPECT_EQ(m.c(2, 2), 2.43926074865630e-06);
  EXPECT_EQ(m.s(2, 2), -1.40026639758800e-06);
  EXPECT_EQ(m.c(70, 70), -6.43069333699900e-10);
  EXPECT_EQ(m.s(70, 70), -1.86195961771390e-10);
  EXPECT_EQ(m.c(70, 67), 3.26482500225450e-10);
}

TEST(GravityReaders, EgmAsciiEgm96) {
  const GravityModel m = read_gravity_model(data("EGM96-truncated-21x21"));
  EXPECT_EQ(m.max_degree, 21);
  EXPECT_EQ(m.max_order, 21);
  EXPECT_EQ(m.gm, 3.986004415e14);  // assumed EGM96 constants (no header in this format)
  EXPECT_EQ(m.radius, 6378136.3);
  EXPECT_FALSE(m.notes.empty());
  EXPECT_EQ(m.c(2, 0), -0.484165371736e-03);
  EXPECT_EQ(m.c(8, 5), -0.255352403037e-07);
  EXPECT_EQ(m.s(8, 5), 0.891462164788e-07);
  EXPECT_EQ(m.c(21, 21), 0.830374873932e-08);
  EXPECT_EQ(m.s(21, 21), -0.375546121742e-08);
}

TEST(GravityReaders, IcgemEigen6s) {
  const GravityModel m = read_gravity_model(data("eigen-6s-truncated.gfc"));
  EXPECT_EQ(m.name, "EIGEN-6S");
  EXPECT_EQ(m.gm, 0.3986004415E+15);
  EXPECT_EQ(m.radius, 0.6378136460E+07);
  EXPECT_EQ(m.tide_system, "tide_free");
  EXPECT_EQ(m.max_degree, 20);
  EXPECT_EQ(m.max_order, 20);
  EXPECT_EQ(m.c(2, 0), -4.84165299820e-04);  // gfct static part at t0
  EXPECT_EQ(m.c(3, 0), 9.57211326674e-07);
  // Per (n, m) ≤ 20 the file has gfct + trnd + 2 acos + 2 asin: five time-variable terms each.
  EXPECT_EQ(m.time_variations.size(),
            5u * (21 * 22 / 2 - 3));  // all but the gfc (0,0), (1,0), (1,1)
}

// ICGEM 2.0 time variation (EIGEN-6S header formula): G(t) = gfct + trnd·Δt + Σ acos cos(2πΔt/P) +
// asin sin(2πΔt/P), Δt in years from t0 = 2005-01-01. The expected value uses the file's literal
// C̄20 records and the day count 2005-01-01 → 2010-01-01 = 1826 d (one leap day, 2008).
TEST(GravityReaders, IcgemTimeVariableTermsEvaluated) {
  const GravityModel m = read_gravity_model(data("eigen-6s-truncated.gfc"));
  const double dt = 1826.0 / 365.25;
  const double two_pi = 2.0 * 3.14159265358979323846;
  const double expected = -4.84165299820e-04 + -1.26059939709e-11 * dt +
                          4.10019292536e-11 * std::cos(two_pi * dt / 1.0) +
                          5.32367408468e-11 * std::sin(two_pi * dt / 1.0) +
                          3.33920225943e-11 * std::cos(two_pi * dt / 0.5) +
                          -2.44369818145e-11 * std::sin(two_pi * dt / 0.5);
  const GravityModel at_2010 =
      gravity_model_at_epoch(m, Epoch::from_calendar(2010, 1, 1, 0, 0, 0.0, TimeScale::TT));
  // Same doubles, same formula, other summation order: a few ulp of C̄20 (1e-19).
  EXPECT_NEAR(at_2010.c(2, 0), expected, 1e-19);
  EXPECT_TRUE(at_2010.time_variations.empty());
  // At t0 the periodic cosines count fully: gfct + acos1 + acos2.
  const GravityModel at_t0 =
      gravity_model_at_epoch(m, Epoch::from_calendar(2005, 1, 1, 0, 0, 0.0, TimeScale::TT));
  EXPECT_NEAR(at_t0.c(2, 0), -4.84165299820e-04 + 4.10019292536e-11 + 3.33920225943e-11, 1e-19);
  // Coefficients beyond the time-variable ones are untouched.
  const GravityModel static_model = default_gravity_model();
  const GravityModel same = gravity_model_at_epoch(static_model, Epoch());
  EXPECT_EQ(same.c(10, 10), static_model.c(10, 10));
}

// ICGEM 1.0: "dot" drift records refer to the t0 of the preceding gfct (EIGEN-5C style).
TEST(GravityReaders, IcgemDotRecordsUseGfctEpoch) {
  const ScratchFile f("dot.gfc",
                      "product_type gravity_field\nearth_gravity_constant 3.986004415E+14\n"
                      "radius 6378136.46\nmax_degree 2\nerrors calibrated\nend_of_head\n"
                      "gfct   2    0 -.484165270522D-03 0.0 0.2709D-10 0.0D+00 20041001\n"
                      "dot    2    0 0.116275500000D-10 0.0 0.0 0.0\n");
  const GravityModel m = read_gravity_model(f.path());
  ASSERT_EQ(m.time_variations.size(), 1u);
  // 2004-10-01 → 2005-10-01 is 365 days.
  const GravityModel later =
      gravity_model_at_epoch(m, Epoch::from_calendar(2005, 10, 1, 0, 0, 0.0, TimeScale::TT));
  EXPECT_NEAR(later.c(2, 0), -0.484165270522e-03 + 0.1162755e-10 * 365.0 / 365.25, 1e-19);
  const ScratchFile orphan("orphan.gfc",
                           "product_type gravity_field\nearth_gravity_constant 3.986004415E+14\n"
                           "radius 6378136.46\nend_of_head\n"
                           "dot    2    0 0.116275500000D-10 0.0 0.0 0.0\n");
  expect_rejected(orphan.path(), 5, "dot");
}

TEST(GravityReaders, PlainAndGzipGiveTheSameModel) {
  const std::string text = slurp(data("EGM96-truncated-21x21"));
  const ScratchFile gz("egm96_copy.gz", text, true);
  const GravityModel a = read_gravity_model(data("EGM96-truncated-21x21"));
  const GravityModel b = read_gravity_model(gz.path());
  for (int n = 0; n <= 21; ++n)
    for (int m = 0; m <= n; ++m) {
      EXPECT_EQ(a.c(n, m), b.c(n, m));
      EXPECT_EQ(a.s(n, m), b.s(n, m));
    }
}

// Corrupted files of the shared data set (the line numbers are those of the files).
TEST(GravityReaders, RejectsHeaderWithoutEndOfHead) {
  // Line 43 hides end_of_head behind '#'; line 44 is the first coefficient record.
  expect_rejected(data("bad-corrupted-01-g007_eigen_coef.gfc"), 44, "end_of_head");
}

TEST(GravityReaders, RejectsTruncatedRecord) {
  expect_rejected(data("bad-corrupted-04-g007_eigen_coef.gfc"), 51, "dot");  // "dot    4"
}

TEST(GravityReaders, RejectsInvalidNormalisation) {
  expect_rejected(data("bad-dummy_invalid_norm_icgem.gfc"), 9, "norm");  // "norm invalid"
}

const char* icgem_header(const std::string& norm) {
  static std::string h;
  h = "product_type gravity_field\nmodelname TEST\nearth_gravity_constant 3.986004415E+14\n"
      "radius 6378136.3\nmax_degree 2\nnorm " +
      norm + "\ntide_system zero_tide\nend_of_head ====\n";
  return h.c_str();
}

// ICGEM allows unnormalized coefficients; they are converted with N_20 = √5, N_22 = √(5/12).
TEST(GravityReaders, ConvertsUnnormalisedIcgem) {
  const ScratchFile f("unnormalised.gfc", std::string(icgem_header("unnormalized")) +
                                              "gfc 0 0 1.0 0.0\n"
                                              "gfc 2 0 -1.0826e-3 0.0\n"
                                              "gfc 2 2 1.5744e-6 -9.0387e-7\n");
  const GravityModel m = read_gravity_model(f.path());
  EXPECT_EQ(m.tide_system, "zero_tide");
  EXPECT_NEAR(m.c(2, 0), -1.0826e-3 / std::sqrt(5.0), 1e-19);
  EXPECT_NEAR(m.c(2, 2), 1.5744e-6 / std::sqrt(5.0 / 12.0), 1e-21);
  EXPECT_NEAR(m.s(2, 2), -9.0387e-7 / std::sqrt(5.0 / 12.0), 1e-21);
}

TEST(GravityReaders, RejectsMalformedRecords) {
  const std::string h = icgem_header("fully_normalized");
  const int first = 9;  // header has 8 lines
  const ScratchFile order_gt_degree("bad_order.gfc", h + "gfc 2 3 1e-6 0.0\n");
  expect_rejected(order_gt_degree.path(), first, "gfc");
  const ScratchFile nan_value("bad_nan.gfc", h + "gfc 2 0 1e-6 0.0\ngfc 2 1 nan 0.0\n");
  expect_rejected(nan_value.path(), first + 1, "gfc");
  const ScratchFile garbage("bad_number.gfc", h + "gfc 2 0 -4.8x-4 0.0\n");
  expect_rejected(garbage.path(), first, "gfc");
  const ScratchFile too_high("bad_degree.gfc", h + "gfc 3 0 1e-6 0.0\n");
  expect_rejected(too_high.path(), first, "gfc");
  const ScratchFile duplicate("bad_dup.gfc", h + "gfc 2 0 1e-6 0.0\ngfc 2 0 1e-6 0.0\n");
  expect_rejected(duplicate.path(), first + 1, "gfc");
  const ScratchFile no_gm("bad_gm.gfc",
                          "product_type gravity_field\nradius 6378136.3\nend_of_head\n"
                          "gfc 2 0 1e-6 0.0\n");
  expect_rejected(no_gm.path(), 3, "earth_gravity_constant");
  const ScratchFile egm("bad.egm", "2 0 -0.484165371736e-03 0.0 0.0 0.0\n2 1 0.1D-9\n");
  expect_rejected(egm.path(), 2, "n=2");
  const ScratchFile cof("bad.cof",
                        "POTFIELD  2  2  1 3.986004415e+14 6.3781363e+06 1.0\n"
                        "RECOEF    2  0   -4.84165374886470e-04\n"
                        "RECOEF    3  0    1.0e-06\n");
  expect_rejected(cof.path(), 3, "RECOEF");
  const ScratchFile unknown("unknown.txt", "hello world\n");
  expect_rejected(unknown.path(), 1, "");
  EXPECT_THROW(read_gravity_model(data("does-not-exist.gfc")), InputError);
}

// The compiled-in default must equal the published EGM96 file, coefficient by coefficient, bit for
// bit (both are the same decimal strings, correctly rounded by the compiler and by strtod).
TEST(GravityReaders, EmbeddedDefaultEqualsEgm96File) {
  const GravityModel embedded = default_gravity_model();
  const GravityModel file = read_gravity_model(data("EGM96-truncated-21x21"));
  EXPECT_EQ(embedded.name, "EGM96");
  EXPECT_EQ(embedded.tide_system, "tide_free");
  EXPECT_EQ(embedded.gm, 3.986004415e14);
  EXPECT_EQ(embedded.radius, 6378136.3);
  ASSERT_EQ(embedded.max_degree, 10);
  ASSERT_EQ(embedded.max_order, 10);
  for (int n = 0; n <= 10; ++n)
    for (int m = 0; m <= n; ++m) {
      EXPECT_EQ(embedded.c(n, m), file.c(n, m)) << n << "," << m;
      EXPECT_EQ(embedded.s(n, m), file.s(n, m)) << n << "," << m;
    }
}

TEST(GravityReaders, NormalisationFactorMatchesFactorials) {
  // N_nm² = (2 − δ_m0)(2n + 1)(n − m)!/(n + m)!, by hand for small cases.
  EXPECT_DOUBLE_EQ(normalisation_factor(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(normalisation_factor(2, 0), std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(normalisation_factor(2, 2), std::sqrt(10.0 / 24.0));
  EXPECT_DOUBLE_EQ(normalisation_factor(3, 1), std::sqrt(2.0 * 7.0 * 2.0 / 24.0));
  EXPECT_DOUBLE_EQ(normalisation_factor(4, 4), std::sqrt(18.0 / 40320.0));
}

}  // namespace
}  // namespace sk
