// The generated C feedback law (sk/geo/da_c_law.hpp, Carcano 2022 §3.3.2 eq. 3.15) against the
// library's own evaluation of the same map (eop_costate_from_map, sk::da::evaluate — a separate
// implementation): the source is written, compiled by the machine's C compiler as strict C99 with
// -Wall -Wextra -Wpedantic -Werror into a shared object, loaded, and evaluated at start/target pairs
// spread over the box; the costates must agree to 1e-14 of |λ0| (the two evaluations differ only in
// the order of the floating-point sums, a few ulps of the largest term).
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "sk/core/constants.hpp"
#include "sk/core/error.hpp"
#include "sk/geo/da_c_law.hpp"
#include "sk/geo/da_targets.hpp"

namespace {

using namespace sk;
using namespace sk::geo;
namespace fs = std::filesystem;

using LawFunction = void (*)(const double*, const double*, double*);

// Writes, compiles and loads the law; returns the function (the library handle stays open).
LawFunction compile_law(const std::string& source, const std::string& tag, std::string& log) {
#ifndef SK_C_COMPILER
  (void)source;
  (void)tag;
  log = "no C compiler was found when the tests were configured";
  return nullptr;
#else
  const fs::path dir = fs::temp_directory_path() / ("sk_da_c_law_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path c = dir / (tag + ".c"), so = dir / (tag + ".so"), err = dir / (tag + ".log");
  std::ofstream(c) << source;
  const std::string cmd = std::string(SK_C_COMPILER) + " -std=c99 -Wall -Wextra -Wpedantic -Werror -O2 -fPIC -shared " +
                          c.string() + " -o " + so.string() + " 2> " + err.string();
  if (std::system(cmd.c_str()) != 0) {
    std::ifstream in(err);
    log = "compilation failed: " + cmd + "\n" + std::string(std::istreambuf_iterator<char>(in), {});
    return nullptr;
  }
  void* handle = ::dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    log = ::dlerror();
    return nullptr;
  }
  return reinterpret_cast<LawFunction>(::dlsym(handle, "sk_da_costate_law"));
#endif
}

class DaCLaw : public ::testing::TestWithParam<int> {};

TEST_P(DaCLaw, GeneratedCodeGivesTheLibrarysCostates) {
  const int order = GetParam();
  const SeedModel m = make_seed_model(SeedModelParameters{}, Epoch::from_calendar(2023, 1, 1));
  const Vec6d xn = nominal_slot_state(m, 60.0 * constants::deg, m.length_unit());
  const double t0 = 20.0 * 86400.0 / m.time_unit();
  const EopMap map = build_eop_map(m, t0, 86400.0, xn, order);
  const std::string source = eop_map_c_source(map, m);
  std::string log;
  const LawFunction law = compile_law(source, "order" + std::to_string(order), log);
  ASSERT_NE(law, nullptr) << log;

  // Starts and targets over the ±0.05° box: δr to ±2 km, δλ, δφ to ±0.05°, rates of a drift.
  std::mt19937_64 rng(1234u + static_cast<unsigned>(order));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    Vec6d ds, dt;
    for (Vec6d* d : {&ds, &dt}) {
      *d << 2.0e3 * u(rng), 0.05 * constants::deg * u(rng), 0.05 * constants::deg * u(rng), 0.3 * u(rng),
          1e-6 * constants::deg * u(rng), 1e-6 * constants::deg * u(rng);
    }
    const Vec6d start = seed_from_physical(m, seed_to_physical(m, xn) + ds);
    const Vec6d target = seed_from_physical(m, seed_to_physical(m, map.ballistic_final) + dt);
    const Vec6d expected = eop_costate_from_map(map, start, target);
    Vec6d got;
    law(start.data(), target.data(), got.data());
    ASSERT_GT(expected.norm(), 0.0);
    worst = std::max(worst, (got - expected).cwiseAbs().maxCoeff() / expected.norm());
  }
  std::printf("order %d: %zu bytes of C, worst |Δλ0|/|λ0| = %.2e\n", order, source.size(), worst);
  EXPECT_LE(worst, 1e-14);
}

INSTANTIATE_TEST_SUITE_P(Orders, DaCLaw, ::testing::Values(1, 2, 3));

TEST(DaCLawInput, RefusesANameThatIsNotACIdentifier) {
  const SeedModel m = make_seed_model(SeedModelParameters{}, Epoch::from_calendar(2023, 1, 1));
  const Vec6d xn = nominal_slot_state(m, 60.0 * constants::deg, m.length_unit());
  const EopMap map = build_eop_map(m, 0.0, 3600.0, xn, 1);
  CLawOptions o;
  for (const char* bad : {"", "1law", "law-x", "law x", "law;int"}) {
    o.function_name = bad;
    try {
      (void)eop_map_c_source(map, m, o);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("function_name"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("is not a C identifier"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((void)eop_map_c_source(EopMap{}, m), InputError);
  // A description cannot close the file's comment early.
  o.function_name = "law";
  o.description = "evil */ int x; /*";
  EXPECT_EQ(eop_map_c_source(map, m, o).find("evil */"), std::string::npos);
}

}  // namespace
