// Every bake command replaces an object's output folder as a whole or not at all (bake/io:
// staged_folder.hpp): a write that fails halfway or a SIGINT while writing leaves the previous set
// byte-identical and no temporary behind; a later run removes what a killed process left; a bake
// whose texels are unbounded writes nothing unless asked to. Faults are injected with
// SHADEBAKE_TEST_WRITE_FAULT (bake/io/write_faults.hpp).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "bake_runner.hpp"

using namespace bake::testing;

namespace {

// Temporaries and staging folders anywhere under `dir`.
std::vector<std::string> temporaries_under(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".staging-") != std::string::npos || name.find(".tmp") != std::string::npos)
      found.push_back(fs::relative(e.path(), dir).string());
  }
  return found;
}

struct Command {
  std::string name;
  std::string previous, next;  // two bakes of the same object with different results
  int fail_after;              // output files written before the injected fault (about half)
};

const std::vector<Command>& commands() {
  static const std::vector<Command> c = {
      {"texture", "texture --model sphere --shader matte --res 16 --quiet --out o",
       "texture --model sphere --shader matte --res 32 --quiet --out o", 4},
      {"svbrdf", "svbrdf --model sphere --shader plastic --res 8 --quiet --out o",
       "svbrdf --model sphere --shader plastic --res 12 --quiet --out o", 4},
      {"lightfield",
       "lightfield --model sphere --shader plastic --surface-res 4 --view-res 1 --camera-res 2 --image-res 4 "
       "--slabs +z --no-brute-force --no-interpolation-estimate --quiet --out o",
       "lightfield --model sphere --shader plastic --surface-res 4 --view-res 1 --camera-res 3 --image-res 4 "
       "--slabs +z --no-brute-force --no-interpolation-estimate --quiet --out o",
       1}};
  return c;
}

void PrintTo(const Command& c, std::ostream* os) { *os << c.name; }

// Runs a bake with a fault injected (the variable set for the child only).
RunResult run_with_fault(const std::string& fault, const std::string& args, const fs::path& dir) {
  ::setenv("SHADEBAKE_TEST_WRITE_FAULT", fault.c_str(), 1);
  RunResult r = run_bake(args, dir);
  ::unsetenv("SHADEBAKE_TEST_WRITE_FAULT");
  return r;
}

class OutputSet : public ::testing::TestWithParam<Command> {};

TEST_P(OutputSet, AWriteFailureHalfwayLeavesThePreviousSetByteIdentical) {
  const Command& c = GetParam();
  const fs::path dir = scratch("output-set-fail-" + c.name);
  ASSERT_EQ(run_bake(c.previous, dir).code, 0);
  const auto before = snapshot(dir / "o");
  ASSERT_GT(before.size(), 4u);
  const RunResult r = run_with_fault("fail:" + std::to_string(c.fail_after), c.next, dir);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("injected write failure"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(dir / "o"), before);
  EXPECT_EQ(temporaries_under(dir / "o"), std::vector<std::string>{});
  // Without the fault the same bake replaces the set.
  ASSERT_EQ(run_bake(c.next, dir).code, 0);
  EXPECT_NE(snapshot(dir / "o"), before);
  EXPECT_EQ(temporaries_under(dir / "o"), std::vector<std::string>{});
}

TEST_P(OutputSet, SigintWhileWritingLeavesThePreviousSetAndNoTemporaries) {
  const Command& c = GetParam();
  const fs::path dir = scratch("output-set-sigint-" + c.name);
  ASSERT_EQ(run_bake(c.previous, dir).code, 0);
  const auto before = snapshot(dir / "o");
  const RunResult r = run_with_fault("signal:" + std::to_string(c.fail_after), c.next, dir);
  EXPECT_EQ(r.signal, SIGINT) << "exit " << r.code << ": " << r.err;
  EXPECT_NE(r.err.find("bake: interrupted"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(dir / "o"), before);
  EXPECT_EQ(temporaries_under(dir / "o"), std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(Commands, OutputSet, ::testing::ValuesIn(commands()),
                         [](const auto& info) { return info.param.name; });

// A process id above Linux's largest (PID_MAX_LIMIT, 2^22): no process has it.
constexpr const char* kDeadPid = "4194305";

TEST(OutputSet, StaleTemporariesAreRemovedByTheNextRun) {
  const fs::path dir = scratch("output-set-stale");
  const std::string bake = "texture --model sphere --shader matte --res 16 --quiet --out o";
  ASSERT_EQ(run_bake(bake, dir).code, 0);
  const fs::path scene = dir / "o" / "sphere-matte";
  const std::string dead = kDeadPid, live = std::to_string(::getpid());
  const std::vector<fs::path> stale = {scene / (".sphere.staging-" + dead + "-0"),
                                       scene / (".manifest.tmp-" + dead + "-3.json"),
                                       scene / "sphere" / "texture" / (".value.tmp-" + dead + "-1.exr")};
  fs::create_directories(stale[0] / "texture");
  std::ofstream(stale[0] / "texture" / "value.exr") << "half";
  std::ofstream(stale[1]) << "{";
  std::ofstream(stale[2]) << "half";
  // A running process's temporary (this test's) is not stale: not even when its object's lock is
  // free (a process stages an object only with its lock held, so one of the bake's own object,
  // found under that lock, is stale whatever its process id).
  const fs::path running = scene / (".other.staging-" + live + "-7");
  fs::create_directories(running);
  const fs::path unlocked = scene / (".sphere.staging-" + live + "-8");
  fs::create_directories(unlocked);
  const RunResult r = run_bake(bake, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(unlocked));
  EXPECT_NE(r.err.find(unlocked.filename().string()), std::string::npos) << r.err;
  for (const fs::path& p : stale) {
    EXPECT_FALSE(fs::exists(p)) << p;
    EXPECT_NE(r.err.find(p.filename().string()), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::exists(running));
  EXPECT_EQ(r.err.find(running.filename().string()), std::string::npos) << r.err;
}

// What another command made in the object's folder survives a bake that does not make it, unchanged.
TEST(OutputSet, OtherProductsOfTheObjectAreKept) {
  const fs::path dir = scratch("output-set-keep");
  ASSERT_EQ(run_bake(commands()[2].previous, dir).code, 0);  // the light field
  ASSERT_EQ(run_bake(commands()[1].previous, dir).code, 0);  // the BRDF maps
  const fs::path object = dir / "o" / "sphere-plastic" / "sphere";
  const auto lightfield = snapshot(object / "lightfield"), svbrdf = snapshot(object / "svbrdf");
  ASSERT_FALSE(lightfield.empty());
  ASSERT_FALSE(svbrdf.empty());
  ASSERT_EQ(run_bake("texture --model sphere --shader plastic --res 16 --quiet --out o", dir).code, 0);
  EXPECT_EQ(snapshot(object / "lightfield"), lightfield);
  EXPECT_EQ(snapshot(object / "svbrdf"), svbrdf);
  EXPECT_TRUE(fs::exists(object / "texture" / "value.exr"));
  EXPECT_EQ(temporaries_under(dir / "o"), std::vector<std::string>{});
}

// Unbounded texels are a failure that names the count and the parameter, and nothing is written;
// --keep-unbounded writes them, counted in stats.json.
TEST(OutputSet, UnboundedTexelsFailAndNameTheParameter) {
  const fs::path dir = scratch("output-set-unbounded");
  ASSERT_EQ(run_bake("texture --model sphere --shader plastic --res 16 --quiet --out o", dir).code, 0);
  const auto before = snapshot(dir / "o");
  const std::string huge = "texture --model sphere --shader plastic --param Ks=1e308 --res 16 --quiet --out o";
  const RunResult r = run_bake(huge, dir);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("texels have unbounded or non-finite bounds"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("caused by the parameter Ks=1e+308"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--keep-unbounded"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(snapshot(dir / "o"), before);
  // A parameter that is not the cause is not named.
  const RunResult two = run_bake(huge + " --param roughness=0.2", dir);
  EXPECT_EQ(two.code, 3);
  EXPECT_EQ(two.err.find("roughness"), std::string::npos) << two.err;
  const RunResult kept = run_bake(huge + " --keep-unbounded", dir);
  ASSERT_EQ(kept.code, 0) << kept.err;
  const auto stats = nlohmann::json::parse(slurp(dir / "o" / "sphere-plastic" / "sphere" / "texture" / "stats.json"));
  EXPECT_GT(stats["texels"]["non_finite"].get<int>(), 0);
}

}  // namespace
