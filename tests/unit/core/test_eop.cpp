// Tests of the EOP readers and interpolation. Truths: the IERS files in shared/data/eop (values read
// back at their own 0h UTC nodes, units checked against the rows as printed), the finals2000A
// column layout of the IERS readme (lines written here from the XML file's values), held-out days
// of the C04 series for interpolation accuracy, and a synthetic table across the 2016 leap second
// where UT1 − TAI is exactly linear.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "sk/core/constants.hpp"
#include "sk/core/eop.hpp"
#include "sk/core/error.hpp"

namespace sk {
namespace {

const std::string eop_dir = std::string(SK_SHARED_DATA_DIR) + "/eop/";
constexpr double as = constants::arcsec;
constexpr double mas = 1e-3 * constants::arcsec;

Epoch utc_midnight(int mjd) { return Epoch::from_mjd(mjd, TimeScale::UTC); }

std::string temp_file(const std::string& name, const std::string& content) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("sk_test_eop_" + name);
  std::ofstream(p) << content;
  return p.string();
}

template <class F>
std::string input_error_text(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Eop, ReadsC04AndReturnsTabulatedValuesAtNodes) {
  const EopTable t = EopTable::read(eop_dir + "eopc04_08_IAU2000.04");
  EXPECT_EQ(t.format(), EopFormat::C04);
  ASSERT_EQ(t.entries().size(), 366u);  // 2004 is a leap year
  EXPECT_EQ(t.entries().front().mjd, 53005);
  EXPECT_EQ(t.entries().back().mjd, 53370);
  // Row "2004   4   6  53101  -0.140842   0.333468  -0.4399545   0.0015310  -0.000205  -0.000136".
  // Interpolation passes through the nodes, so at 0h UTC the row comes back (to 1e-15 relative).
  const EopValues v = t.at(utc_midnight(53101));
  EXPECT_NEAR(v.xp, -0.140842 * as, 1e-18);
  EXPECT_NEAR(v.yp, 0.333468 * as, 1e-18);
  EXPECT_NEAR(v.dut1, -0.4399545, 1e-12);
  EXPECT_NEAR(v.lod, 0.0015310, 1e-15);
  EXPECT_NEAR(v.dx, -0.000205 * as, 1e-18);
  EXPECT_NEAR(v.dy, -0.000136 * as, 1e-18);
  EXPECT_EQ(v.dpsi, 0.0);
  EXPECT_TRUE(t.covers(Epoch::parse("2004-12-31T00:00:00")));
  EXPECT_FALSE(t.covers(Epoch::parse("2004-12-31T00:00:01")));
  EXPECT_FALSE(t.covers(Epoch::parse("2003-12-31T23:59:59")));
  EXPECT_EQ(t.first_epoch().to_iso(TimeScale::UTC, 0), "2004-01-01T00:00:00");
}

// Vallado's Example 3-15 EOP (xp = −0.140682", yp = 0.333309", UT1−UTC = −0.4399619 s, dX =
// −0.000205", dY = −0.000136") came from an earlier C04 series at 0h of the day. dX, dY are the 08
// row's to the printed digits; the 08 series interpolated to 07:51:28 differs from the rest by the
// series revision plus 7.9 h of pole motion (≈ 1 mas) and of UT1 drift (≈ 0.5 ms): tolerances 2 mas
// and 1 ms.
TEST(Eop, C04AtValladoEpochIsCloseToTheExampleValues) {
  const EopTable t = EopTable::read(eop_dir + "eopc04_08_IAU2000.04");
  const EopValues v = t.at(Epoch::parse("2004-04-06T07:51:28.386009"));
  EXPECT_NEAR(v.xp, -0.140682 * as, 2 * mas);
  EXPECT_NEAR(v.yp, 0.333309 * as, 2 * mas);
  EXPECT_NEAR(v.dut1, -0.4399619, 1e-3);
  const EopValues v0 = t.at(utc_midnight(53101));
  EXPECT_NEAR(v0.dx, -0.000205 * as, 0.0005 * mas);
  EXPECT_NEAR(v0.dy, -0.000136 * as, 0.0005 * mas);
}

TEST(Eop, ReadsFinalsXmlPreferringBulletinB) {
  const EopTable t = EopTable::read(eop_dir + "finals2000A.2002.xml");
  EXPECT_EQ(t.format(), EopFormat::Finals2000AXml);
  ASSERT_EQ(t.entries().size(), 365u);
  // First set: Bulletin B X = −0.177000", Y = 0.293620", UT1−UTC = −0.1158230 s, dX = 0.591 mas,
  // dY = 0.263 mas; LOD only in Bulletin A: 0.8108 ms.
  const EopTable::Entry& e = t.entries().front();
  EXPECT_EQ(e.mjd, 52275);
  EXPECT_NEAR(e.values.xp, -0.177000 * as, 1e-18);
  EXPECT_NEAR(e.values.yp, 0.293620 * as, 1e-18);
  EXPECT_NEAR(e.values.dut1, -0.1158230, 1e-15);
  EXPECT_NEAR(e.values.lod, 0.8108e-3, 1e-15);
  EXPECT_NEAR(e.values.dx, 0.591 * mas, 1e-18);
  EXPECT_NEAR(e.values.dy, 0.263 * mas, 1e-18);
  EXPECT_EQ(t.entries().back().mjd, 52639);
}

// The classic fixed-column finals2000A text: lines written from the XML file's values in the
// layout of the IERS readme.finals2000A, read back, must give the XML reader's values.
std::string finals_line(int mjd, const EopValues& a, const EopValues* b, bool with_lod) {
  const CalendarTime c = utc_midnight(mjd).calendar();
  const int y = c.year % 100, m = c.month, d = c.day;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%02d%02d%02d %8.2f I %9.6f%9.6f %9.6f%9.6f  I%10.7f%10.7f ", y, m, d,
                static_cast<double>(mjd), a.xp / as, 0.000041, a.yp / as, 0.000069, a.dut1,
                0.0000175);
  std::string line = buf;
  if (with_lod) {
    std::snprintf(buf, sizeof buf, "%7.4f%7.4f", a.lod * 1e3, 0.006);
    line += buf;
  } else {
    line += std::string(14, ' ');
  }
  std::snprintf(buf, sizeof buf, "  I %9.3f%9.3f %9.3f%9.3f", a.dx / mas, 0.294, a.dy / mas, 0.340);
  line += buf;
  if (b) {
    std::snprintf(buf, sizeof buf, "%10.6f%10.6f%11.7f%10.3f%10.3f", b->xp / as, b->yp / as,
                  b->dut1, b->dx / mas, b->dy / mas);
    line += buf;
  }
  return line;
}

TEST(Eop, ReadsClassicFinals2000AText) {
  const EopTable xml = EopTable::read(eop_dir + "finals2000A.2002.xml");
  std::string text;
  // Ten days with Bulletin B (values from the XML's Bulletin B, so they must come back), then ten
  // with Bulletin A only (synthetic A values: the B ones shifted), then one line without values.
  for (std::size_t i = 0; i < 10; ++i) {
    const EopTable::Entry& e = xml.entries()[i];
    text += finals_line(e.mjd, e.values, &e.values, true) + "\n";
  }
  for (std::size_t i = 10; i < 20; ++i) {
    EopValues a = xml.entries()[i].values;
    a.xp += 1 * mas;
    text += finals_line(xml.entries()[i].mjd, a, nullptr, i % 2 == 0) + "\n";
  }
  text += "020121 52295.00" + std::string(70, ' ') + "\n";  // a future day: no values at all
  const EopTable t = EopTable::read(temp_file("finals.txt", text));
  EXPECT_EQ(t.format(), EopFormat::Finals2000A);
  ASSERT_EQ(t.entries().size(), 20u);
  for (std::size_t i = 0; i < 20; ++i) {
    const EopValues& got = t.entries()[i].values;
    const EopValues& want = xml.entries()[i].values;
    EXPECT_EQ(t.entries()[i].mjd, xml.entries()[i].mjd);
    // Print resolution of the layout: 1e-6" (pole), 1e-7 s (UT1), 1e-4 ms (LOD), 1e-3 mas.
    EXPECT_NEAR(got.xp, want.xp + (i >= 10 ? 1 * mas : 0.0), 0.6e-6 * as) << i;
    EXPECT_NEAR(got.yp, want.yp, 0.6e-6 * as);
    EXPECT_NEAR(got.dut1, want.dut1, 0.6e-7);
    EXPECT_NEAR(got.lod, (i < 10 || i % 2 == 0) ? want.lod : 0.0, 0.6e-7);
    EXPECT_NEAR(got.dx, want.dx, 0.6e-3 * mas);
    EXPECT_NEAR(got.dy, want.dy, 0.6e-3 * mas);
  }
}

TEST(Eop, MergesConsecutiveFiles) {
  const EopTable t = EopTable::read(
      std::vector<std::string>{eop_dir + "eopc04_08_IAU2000.03", eop_dir + "eopc04_08_IAU2000.04"});
  ASSERT_EQ(t.entries().size(), 731u);
  for (std::size_t i = 1; i < t.entries().size(); ++i)
    EXPECT_EQ(t.entries()[i].mjd, t.entries()[i - 1].mjd + 1);
  // Across the file boundary: between the 2003-12-31 and 2004-01-01 rows.
  const EopValues v = t.at(Epoch::parse("2003-12-31T12:00:00"));
  EXPECT_GT(v.dut1, -0.3895824);
  EXPECT_LT(v.dut1, -0.3890596);
}

// Interpolation accuracy on real data: drop every other day of the 2003 C04 series and interpolate
// the dropped days from the rest (2-day spacing, twice the real one, so the errors bound those of the
// daily table from above). There is no outside figure for this error on this data, so the test
// asserts the comparison only: the four-point Lagrange interpolation (the IERS choice) must beat
// linear on both UT1 and the pole. Measured (printed): UT1 131 µs vs 249 µs, pole 0.42 vs 0.51 mas;
// the residual is the fortnightly and monthly zonal-tide signal in UT1 that 2-day sampling aliases.
TEST(Eop, InterpolationOfHeldOutDays) {
  const EopTable full = EopTable::read(eop_dir + "eopc04_08_IAU2000.03");
  std::vector<EopTable::Entry> even;
  for (std::size_t i = 0; i < full.entries().size(); i += 2) even.push_back(full.entries()[i]);
  const EopTable lagrange = EopTable::from_entries(even, "even days", EopInterpolation::Lagrange4);
  const EopTable linear = EopTable::from_entries(even, "even days", EopInterpolation::Linear);
  double max_ut1_lagrange = 0, max_ut1_linear = 0, max_pole_lagrange = 0, max_pole_linear = 0;
  for (std::size_t i = 1; i + 1 < full.entries().size(); i += 2) {
    const EopTable::Entry& truth = full.entries()[i];
    const Epoch t = utc_midnight(truth.mjd);
    const EopValues a = lagrange.at(t), b = linear.at(t);
    max_ut1_lagrange = std::max(max_ut1_lagrange, std::abs(a.dut1 - truth.values.dut1));
    max_ut1_linear = std::max(max_ut1_linear, std::abs(b.dut1 - truth.values.dut1));
    max_pole_lagrange = std::max(max_pole_lagrange, std::hypot(a.xp - truth.values.xp, a.yp - truth.values.yp));
    max_pole_linear = std::max(max_pole_linear, std::hypot(b.xp - truth.values.xp, b.yp - truth.values.yp));
  }
  std::printf("held-out days, max error: UT1 Lagrange %.1f us, linear %.1f us; pole Lagrange %.3f "
              "mas, linear %.3f mas\n",
              max_ut1_lagrange * 1e6, max_ut1_linear * 1e6, max_pole_lagrange / mas,
              max_pole_linear / mas);
  EXPECT_LT(max_ut1_lagrange, max_ut1_linear);
  EXPECT_LT(max_pole_lagrange, max_pole_linear);
}

// Across the leap second at the end of 2016 UT1 − UTC jumps by +1 s while UT1 − TAI is smooth.
// With UT1 − TAI exactly linear in the table, interpolation must return it exactly everywhere in
// the window, including inside 23:59:60 (a naive interpolation of UT1 − UTC would be off by up to
// 0.75 s here).
TEST(Eop, LeapSecondInsideTheInterpolationWindow) {
  // TAI − UTC = 36 s before 2017-01-01 (MJD 57754), 37 s from then on.
  auto ut1_minus_tai = [](double tai_mjd) { return -36.4 - 0.001 * (tai_mjd - 57750.0); };
  std::vector<EopTable::Entry> entries;
  for (int mjd = 57750; mjd <= 57758; ++mjd) {
    const double dat = mjd < 57754 ? 36.0 : 37.0;
    EopTable::Entry e;
    e.mjd = mjd;
    e.values.dut1 = ut1_minus_tai(mjd + dat / 86400.0) + dat;
    entries.push_back(e);
  }
  for (EopInterpolation method : {EopInterpolation::Lagrange4, EopInterpolation::Linear}) {
    const EopTable t = EopTable::from_entries(entries, "synthetic", method);
    for (const char* when : {"2016-12-31T12:00:00", "2016-12-31T23:59:59.5", "2016-12-31T23:59:60.5",
                             "2017-01-01T00:00:00", "2017-01-01T06:00:00", "2017-01-02T18:00:00"}) {
      const Epoch e = Epoch::parse(when);
      const double expected = ut1_minus_tai(e.mjd(TimeScale::TAI)) + e.tai_minus_utc();
      EXPECT_NEAR(t.at(e).dut1, expected, 1e-9) << when;  // 1e-9 s: rounding of MJD abscissae
    }
  }
}

TEST(Eop, OutsideTheSpanIsAnInputError) {
  const EopTable t = EopTable::read(eop_dir + "eopc04_08_IAU2000.04");
  const std::string msg = input_error_text([&] { (void)t.at(Epoch::parse("2005-01-01T12:00:00")); });
  EXPECT_NE(msg.find("eopc04_08_IAU2000.04"), std::string::npos) << msg;
  EXPECT_NE(msg.find("outside"), std::string::npos) << msg;
}

TEST(Eop, BadFilesAreInputErrorsNamingFileLineAndColumn) {
  EXPECT_NE(input_error_text([] { (void)EopTable::read("/nonexistent/eop.txt"); })
                .find("/nonexistent/eop.txt"),
            std::string::npos);
  EXPECT_NE(input_error_text([] { (void)EopTable::read(temp_file("garbage", "hello\nworld\n")); })
                .find("not a recognised"),
            std::string::npos);

  // A C04 file with one corrupted number on its third data line.
  std::ifstream in(eop_dir + "eopc04_08_IAU2000.04");
  std::string line, content;
  int n = 0, corrupted_line = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("2004   1   3", 0) == 0) {
      line.replace(line.find("-0.39"), 5, "-0.3x");
      corrupted_line = n;
    }
    content += line + "\n";
  }
  ASSERT_GT(corrupted_line, 0);
  const std::string path = temp_file("corrupt_c04", content);
  const std::string msg = input_error_text([&] { (void)EopTable::read(path); });
  EXPECT_NE(msg.find(path + ":" + std::to_string(corrupted_line)), std::string::npos) << msg;
  EXPECT_NE(msg.find("UT1-UTC"), std::string::npos) << msg;

  // UT1 − UTC given in ms by mistake (−389.58 instead of −0.38958) is implausible.
  const std::string ms = temp_file(
      "ms_c04", "2004   1   1  53005   0.031236   0.154053  -389.5824   0.0004715   0.000016  "
                "-0.000132\n2004   1   2  53006   0.028865   0.153841  -0.3900752   0.0004016   "
                "0.000041  -0.000121\n");
  EXPECT_NE(input_error_text([&] { (void)EopTable::read(ms); }).find("implausible"),
            std::string::npos);
  // MJD that does not match the date.
  const std::string mjd = temp_file(
      "mjd_c04", "2004   1   1  53006   0.031236   0.154053  -0.3895824   0.0004715   0.000016  "
                 "-0.000132\n2004   1   2  53007   0.028865   0.153841  -0.3900752   0.0004016   "
                 "0.000041  -0.000121\n");
  EXPECT_NE(input_error_text([&] { (void)EopTable::read(mjd); }).find("does not match"),
            std::string::npos);
  // Days out of order.
  EXPECT_THROW(EopTable::from_entries({{53006, {}}, {53005, {}}}, "x"), InputError);
  EXPECT_THROW(EopTable::from_entries({{53006, {}}}, "x"), InputError);
}

TEST(Eop, NoEopNoticeSaysWhatIsZero) {
  const std::string s = no_eop_notice();
  EXPECT_NE(s.find("UT1-UTC"), std::string::npos);
  EXPECT_NE(s.find("polar motion"), std::string::npos);
  EXPECT_NE(s.find("zero"), std::string::npos);
}

}  // namespace
}  // namespace sk
