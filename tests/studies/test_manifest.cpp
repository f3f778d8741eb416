// Manifests: parsing, every error class (file:line: key), expansion and run identity.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/world.hpp"
#include "studies/manifest.hpp"
#include "studies/parameters.hpp"
#include "studies/scenario.hpp"
#include "studies/scenario_table.hpp"
#include "tables/bodies.hpp"

using namespace regolith::core;
using namespace regolith::tables;
using namespace regolith::studies;

namespace {

const char* kGood = R"(schema = 1
[study]
name = "consolidation-check"
scenario = "consolidation"
root_seed = 20170101
[sweep]
gravity = [0.1667, 1.0]
environment = ["terrestrial", "lunar"]
seed = [1, 2]
"material.friction" = [0.5, 1.0]
[specimen]
length = 0.1
height = 0.05
[environments.hot]
layer_thickness = 1.0e-8
)";

// Expects parsing to fail with a message that starts "test.toml:LINE: KEY".
void expectError(const std::string& text, int line, const std::string& key, const std::string& words = "") {
  try {
    parseManifest(text, "test.toml");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const ManifestError& e) {
    const std::string msg = e.what();
    const std::string prefix = key.empty() ? fmt::format("test.toml:{}:", line)  // line:column
                                           : fmt::format("test.toml:{}: {}", line, key);
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << msg;
    EXPECT_NE(msg.find(words), std::string::npos) << msg;
  }
}

// kGood's first ten lines (study and sweep), to append one table to.
std::string withLine(const std::string& extra) {
  const std::string good = kGood;
  return good.substr(0, good.find("[specimen]")) + extra;
}

}  // namespace

TEST(Manifest, ParsesAndExpandsTheCartesianProduct) {
  const Manifest m = parseManifest(kGood, "test.toml");
  EXPECT_EQ(m.name, "consolidation-check");
  EXPECT_EQ(m.scenario, "consolidation");
  const auto runs = expand(m);
  ASSERT_EQ(runs.size(), 16u);
  std::set<std::string> ids;
  for (const auto& r : runs) ids.insert(r.id);
  EXPECT_EQ(ids.size(), 16u);
  // Set in the manifest, defaulted otherwise.
  EXPECT_DOUBLE_EQ(getReal(runs[0].params, "specimen.length"), 0.1);
  EXPECT_DOUBLE_EQ(getReal(runs[0].params, "material.kn"), 7.5e7);
  EXPECT_EQ(getString(runs[0].params, "run.environment"), "terrestrial");
  // The last axis varies fastest.
  EXPECT_DOUBLE_EQ(getReal(runs[0].params, "material.friction"), 0.5);
  EXPECT_DOUBLE_EQ(getReal(runs[1].params, "material.friction"), 1.0);
  EXPECT_EQ(runs[0].swept.size(), 4u);
}

TEST(Manifest, ARunThatSetsNothingHasTheModelsValues) {
  // docs/model.md §1-3: Table 1 and the marked choices, as a run resolves them with nothing set.
  const auto runs = expand(parseManifest("schema = 1\n[study]\nname = \"defaults\"\nscenario = \"cutting\"\n", "test.toml"));
  ASSERT_EQ(runs.size(), 1u);
  const ParamSet& p = runs[0].params;
  const Material m = materialFrom(p);
  EXPECT_EQ(m.density, 2600.0);
  EXPECT_EQ(m.kn, 7.5e7);
  EXPECT_EQ(m.ks, 5.0e7);
  EXPECT_EQ(m.friction, 1.0);
  EXPECT_EQ(m.rolling_beta, 1.3);
  EXPECT_EQ(m.damping_ratio, 0.4);
  EXPECT_EQ(m.shear_damping_ratio, 0.4);
  EXPECT_EQ(m.rolling_kappa, 0.5);
  EXPECT_EQ(m.rolling_damping, 0.0);
  EXPECT_EQ(m.common_radius, CommonRadius::Harmonic);
  EXPECT_EQ(m.stiffness_is, StiffnessReading::Contact);
  EXPECT_TRUE(m.damping_clamp);
  EXPECT_EQ(m.lever_arm, LeverArm::Radius);
  EXPECT_EQ(diskLaw(m, builtinEnvironment("terrestrial")).leverArm(1e-3, 1e-7), 1e-3);  // the rim, to the bit
  EXPECT_EQ(getReal(p, "walls.blade_friction"), 0.5);
  EXPECT_EQ(getString(p, "run.environment"), "terrestrial");

  // The bin's walls: floor mu 1, sides 0, and neither rolling resistance nor adhesion, even in
  // vacuum (docs/model.md §3: both are per-wall switches, off unless a wall asks).
  const Environment lunar = builtinEnvironment("lunar");
  World w(m, lunar);
  addBin(w, 0.5, 0.15, getReal(p, "walls.floor_friction"), getReal(p, "walls.side_friction"));
  ASSERT_EQ(w.numWalls(), 3u);
  EXPECT_EQ(w.wall(w.wallIndex("floor")).surface.friction, 1.0);
  for (const char* side : {"left", "right"}) EXPECT_EQ(w.wall(w.wallIndex(side)).surface.friction, 0.0) << side;
  for (std::size_t i = 0; i < w.numWalls(); ++i) {
    const ContactLaw law = wallLaw(m, lunar, w.wall(i).surface);
    EXPECT_FALSE(law.rolling) << w.wall(i).name;
    EXPECT_EQ(law.vdw_pressure, 0.0) << w.wall(i).name;
  }
  EXPECT_GT(diskLaw(m, lunar).vdw_pressure, 0.0);  // the disks' own contacts do attract
}

TEST(Manifest, IdentityIsContentDerived) {
  const auto a = expand(parseManifest(kGood, "a.toml"));
  // Same parameters in another file, another study name, keys reordered: same ids.
  std::string renamed = kGood;
  renamed.replace(renamed.find("consolidation-check"), 19, "another-name");
  const auto b = expand(parseManifest(renamed, "b.toml"));
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].id, b[k].id);
  // Any change of a parameter: new ids.
  std::string changed = kGood;
  changed.replace(changed.find("height = 0.05"), 13, "height = 0.06");
  const auto c = expand(parseManifest(changed, "c.toml"));
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NE(a[k].id, c[k].id);
  // Setting a parameter to its default changes nothing.
  const auto d = expand(parseManifest(std::string(kGood) + "[time]\nstep_fraction = 0.15\n", "d.toml"));
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].id, d[k].id);
}

TEST(Manifest, ParametersAddedLaterKeepEarlierIdsAtTheirDefault) {
  // kGood with the consolidation's gravity applied at once, as before the ramp was added.
  const std::string legacy = std::string(kGood) + "[consolidation]\ngravity_ramp_time = 0.0\n";
  const auto runs = expand(parseManifest(legacy, "test.toml"));
  // The ids of kGood as builds before lift_froude issued them (579814d), and again now. A
  // parameter added without omit_at_default or a legacy_value, or a changed default, changes
  // them all, and every study made before starts again: if this fails, that is what happened.
  EXPECT_EQ(runs[0].id, "10745d0f4866");
  EXPECT_EQ(stageKey(runs[0].params, Stage::Specimen), "39005c83c9fd");
  // Added later, at its default or its legacy value: not in the identity, so the id is that
  // of the set without it.
  ParamSet before = runs[0].params;
  for (const auto& spec : parameterTable())
    if (spec.omit_at_default || spec.legacy_value) {
      EXPECT_EQ(before.at(spec.path), spec.omit_at_default ? spec.default_value : *spec.legacy_value) << spec.path;
      before.erase(spec.path);
    }
  EXPECT_EQ(shortHash(canonicalJson(before)), runs[0].id);
  // Set to another value, it is in the identity (the lever arm from the specimen on).
  const auto lever = expand(parseManifest(std::string(kGood) + "[material]\nlever_arm = \"contact_point\"\n", "l.toml"));
  EXPECT_EQ(materialFrom(lever[0].params).lever_arm, LeverArm::ContactPoint);
  EXPECT_NE(lever[0].id, runs[0].id);
  EXPECT_NE(stageKey(lever[0].params, Stage::Specimen), stageKey(runs[0].params, Stage::Specimen));
  const auto slow = expand(parseManifest(std::string(kGood) + "[repose]\nlift_froude = 0.01\n", "s.toml"));
  EXPECT_NE(slow[0].id, runs[0].id);
  // A run.json written before such a parameter existed, or with it at its default, is the same
  // run; with another value, it is not.
  const auto stored = [](const ParamSet& p) { return nlohmann::json::parse(canonicalJson(p)); };
  EXPECT_EQ(fromJson(stored(runs[0].params)), runs[0].params);  // each type comes back as itself
  EXPECT_TRUE(sameIdentity(stored(before), runs[0].params));
  EXPECT_TRUE(sameIdentity(stored(runs[0].params), runs[0].params));
  EXPECT_FALSE(sameIdentity(stored(slow[0].params), runs[0].params));
  EXPECT_FALSE(sameIdentity(stored(runs[1].params), runs[0].params));
  EXPECT_FALSE(sameIdentity(nlohmann::json{{"seed", nullptr}}, runs[0].params));  // unreadable: not this run
  // A record from before gets back the values that reproduce the behaviour of then.
  EXPECT_EQ(withParametersAddedSince(before), runs[0].params);
  EXPECT_EQ(withParametersAddedSince(slow[0].params), slow[0].params);
}

TEST(Manifest, LammpsReadingsOfTheLimitsAreSwitchesOffByDefault) {
  const auto runs = expand(parseManifest(kGood, "test.toml"));
  const Material m = materialFrom(runs[0].params);
  EXPECT_EQ(m.limit_normal, LimitNormal::Elastic);
  EXPECT_EQ(m.sliding_cap, SlidingCap::Spring);
  const auto lammps = expand(parseManifest(
      std::string(kGood) + "[material]\nlimit_normal = \"total\"\nsliding_cap = \"spring_and_dashpot\"\n", "l.toml"));
  const Material l = materialFrom(lammps[0].params);
  EXPECT_EQ(l.limit_normal, LimitNormal::Total);
  EXPECT_EQ(l.sliding_cap, SlidingCap::SpringAndDashpot);
  EXPECT_NE(lammps[0].id, runs[0].id);
  try {
    parseManifest(std::string(kGood) + "[material]\nsliding_cap = \"dashpot\"\n", "bad.toml");
    FAIL() << "an unknown reading was taken";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("sliding_cap"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.toml"), std::string::npos) << e.what();
  }
}

TEST(Manifest, ANewDefaultBehaviourGetsNewIdsAndLeavesTheSpecimenAlone) {
  // The gravity ramp's default is not the behaviour from before it (at once): runs at the
  // default are new computations with new ids and consolidated grounds, on the same specimen.
  const auto now = expand(parseManifest(kGood, "test.toml"));
  const auto before = expand(parseManifest(std::string(kGood) + "[consolidation]\ngravity_ramp_time = 0.0\n", "b.toml"));
  ASSERT_EQ(now.size(), before.size());
  for (std::size_t k = 0; k < now.size(); ++k) {
    EXPECT_NE(now[k].id, before[k].id);
    EXPECT_NE(stageKey(now[k].params, Stage::Consolidation), stageKey(before[k].params, Stage::Consolidation));
    EXPECT_EQ(stageKey(now[k].params, Stage::Specimen), stageKey(before[k].params, Stage::Specimen));
  }
  // A run.json from before the ramp existed is the run at the legacy value, not at the default.
  ParamSet stored = before[0].params;
  stored.erase("consolidation.gravity_ramp_time");
  EXPECT_TRUE(sameIdentity(nlohmann::json::parse(canonicalJson(stored)), before[0].params));
  EXPECT_FALSE(sameIdentity(nlohmann::json::parse(canonicalJson(stored)), now[0].params));
  // A biaxial test never settles a ground under gravity: the ramp is not part of its identity.
  const std::string biaxial = "schema = 1\n[study]\nname = \"b\"\nscenario = \"biaxial\"\nroot_seed = 1\n";
  const auto b_now = expand(parseManifest(biaxial, "b.toml"));
  const auto b_before = expand(parseManifest(biaxial + "[consolidation]\ngravity_ramp_time = 0.0\n", "b.toml"));
  const auto b_other = expand(parseManifest(biaxial + "[consolidation]\ngravity_ramp_time = 3.0\n", "b.toml"));
  EXPECT_EQ(b_now[0].id, b_before[0].id);
  EXPECT_EQ(b_other[0].id, b_before[0].id);
}

TEST(Manifest, SpecimenStageIsSharedByEveryRunOfASeed) {
  const auto runs = expand(parseManifest(kGood, "test.toml"));
  std::set<std::string> specimens, consolidated;
  for (const auto& r : runs) {
    specimens.insert(stageKey(r.params, Stage::Specimen));
    consolidated.insert(stageKey(r.params, Stage::Consolidation));
  }
  EXPECT_EQ(specimens.size(), 2u);  // one per seed: gravity, environment, friction don't enter
  EXPECT_EQ(consolidated.size(), 16u);
}

TEST(Manifest, WorkEstimateFollowsEachScenariosTimeBound) {
  // N disks x (time bound / dt): the biaxial test's bound is its isotropic stage plus the
  // shear, max_strain / strain_rate, so four times the rate is nearly a quarter of the work.
  auto work = [](const std::string& scenario, const std::string& extra) {
    const std::string text = fmt::format(
        "schema = 1\n[study]\nname = \"w\"\nscenario = \"{}\"\nroot_seed = 1\n{}", scenario, extra);
    const auto runs = expand(parseManifest(text, "w.toml"));
    const JobWork w = estimateJobWork(runs.at(0).params, scenario);
    return w.consolidation + w.run;
  };
  const std::string slow = "[biaxial]\nisotropic_max_time = 0.25\nstrain_rate = 0.05\nmax_strain = 0.15\n";
  const std::string fast = "[biaxial]\nisotropic_max_time = 0.25\nstrain_rate = 0.2\nmax_strain = 0.15\n";
  EXPECT_NEAR(work("biaxial", slow) / work("biaxial", fast), (0.25 + 3.0) / (0.25 + 0.75), 1e-12);
  // The slump is counted on top of the consolidation bound, as the cut is.
  const double consolidation = work("consolidation", "");
  EXPECT_GT(consolidation, 0.0);
  EXPECT_NEAR(work("repose", "[repose]\nmax_time = 10.0\n") / consolidation,
              1.0 + 10.0 / getReal(expand(parseManifest(kGood, "test.toml"))[0].params, "consolidation.max_time"),
              1e-12);

  // Per job: the consolidation scenario's run is its ground. The specimen: every layer to its
  // time limit on half the disks.
  const auto jobs = [](const std::string& scenario, const std::string& extra) {
    const auto runs = expand(parseManifest(
        fmt::format("schema = 1\n[study]\nname = \"w\"\nscenario = \"{}\"\nroot_seed = 1\n{}", scenario, extra), "w.toml"));
    return estimateJobWork(runs.at(0).params, scenario);
  };
  const JobWork repose = jobs("repose", "[repose]\nmax_time = 10.0\n");
  EXPECT_DOUBLE_EQ(repose.consolidation, consolidation);
  EXPECT_DOUBLE_EQ(jobs("consolidation", "").consolidation, 0.0);
  EXPECT_DOUBLE_EQ(jobs("consolidation", "").run, consolidation);
  const ParamSet p = expand(parseManifest(kGood, "test.toml"))[0].params;
  EXPECT_NEAR(repose.specimen / consolidation,
              0.5 * static_cast<double>(getInt(p, "specimen.layers")) * getReal(p, "specimen.max_layer_time") /
                  getReal(p, "consolidation.max_time"),
              1e-12);
}

TEST(Manifest, ReplicateSeedDependsOnRootAndReplicateOnly) {
  EXPECT_EQ(replicateSeed(20170101, 1), replicateSeed(20170101, 1));
  EXPECT_NE(replicateSeed(20170101, 1), replicateSeed(20170101, 2));
  EXPECT_NE(replicateSeed(20170101, 1), replicateSeed(20170102, 1));
}

TEST(Manifest, EnvironmentsBuiltInAndUserDefined) {
  std::string text = kGood;
  text.replace(text.find(R"(["terrestrial", "lunar"])"), 24, R"(["terrestrial", "hot"])");
  const auto runs = expand(parseManifest(text, "test.toml"));
  bool saw_hot = false;
  for (const auto& r : runs)
    if (getString(r.params, "run.environment") == "hot") {
      saw_hot = true;
      EXPECT_DOUBLE_EQ(getReal(r.params, "environment.layer_thickness"), 1.0e-8);
      EXPECT_TRUE(getBool(r.params, "environment.vdw"));
    }
  EXPECT_TRUE(saw_hot);
}

TEST(Manifest, ErrorsNameFileLineAndKey) {
  // syntax
  expectError("schema = 1\n[study\n", 2, "", "TOML syntax");
  // schema
  expectError("[study]\nname = \"x\"\n", 1, "schema", "missing");
  expectError("schema = 2\n", 1, "schema", "schema = 1");
  // unknown keys, in every table
  expectError(withLine("[material]\nfrictoin = 0.5\n"), 12, "material.frictoin", "unknown parameter");
  expectError(withLine("[blade]\nangle = 0\n"), 11, "blade", "unknown key");
  expectError(withLine("[environments.hot2]\nhamakr = 1e-20\n"), 12, "environments.hot2.hamakr", "unknown key");
  expectError("schema = 1\n[study]\nname = \"x\"\nscenario = \"cutting\"\nseed = 3\n", 5, "study.seed", "unknown key");
  // wrong types
  expectError(withLine("[material]\nkn = \"stiff\"\n"), 12, "material.kn", "expected a number, got a string");
  expectError(withLine("[specimen]\nlayers = 2.5\n"), 12, "specimen.layers", "expected an integer");
  expectError(withLine("[time]\nforce_step = 1\n"), 12, "time.force_step", "expected a boolean");
  // out of range, bad choices
  expectError(withLine("[material]\ndamping_ratio = 1.5\n"), 12, "material.damping_ratio", "out of range");
  expectError(withLine("[material]\nkn = 0\n"), 12, "material.kn", "must be > 0");
  expectError(withLine("[material]\ncommon_radius = \"geometric\"\n"), 12, "material.common_radius", "harmonic, mean");
  expectError(withLine("[specimen]\nvoid_ratio = 0.1\n"), 12, "specimen.void_ratio", "out of range");
  // inconsistent combinations, reported at the key's line
  expectError(withLine("[specimen]\nd_min = 2.5e-3\n"), 12, "specimen.d_min", "exceeds d_max");
  expectError(withLine("[time]\nstep_fraction = 0.35\n"), 12, "time.step_fraction", "stability guard");
  expectError(withLine("[repose]\ndamping_ratio = -0.5\n"), 12, "repose.damping_ratio", "neither -1");
  // sweeps
  expectError("schema = 1\n[study]\nname = \"x\"\nscenario = \"cutting\"\n[sweep]\nenvironment = [\"mars\"]\n", 6,
              "sweep.environment", "mars");
  expectError("schema = 1\n[study]\nname = \"x\"\nscenario = \"cutting\"\n[sweep]\ngravity = [1.0, 1.0]\n", 6,
              "sweep.gravity", "twice");
  expectError("schema = 1\n[study]\nname = \"x\"\nscenario = \"cutting\"\n[sweep]\ngravity = [-1.0]\n", 6,
              "sweep.gravity", "out of range");
  expectError("schema = 1\n[study]\nname = \"x\"\nscenario = \"cutting\"\n[sweep]\n\"material.frict\" = [1]\n", 6,
              "sweep.material.frict", "unknown parameter");
  expectError(withLine("[material]\nfriction = 0.7\n"), 10, "sweep.material.friction", "set it in one place");
  expectError("schema = 1\n[study]\nname = \"x\"\nscenario = \"digging\"\n", 4, "study.scenario", "digging");
}

// The scenario table is the one list: every entry is a scenario a manifest may name, with the
// stage its runs start from, and a name outside it is refused with the table's names.
TEST(Manifest, EveryScenarioOfTheTableIsOneAManifestMayName) {
  const std::set<std::string> from_ground = {"cutting", "repose"};
  std::set<std::string> names;
  for (const ScenarioKind& k : scenarioTable()) {
    names.insert(k.name);
    const Manifest m = parseManifest(fmt::format("schema = 1\n[study]\nname = \"s\"\nscenario = \"{}\"\n", k.name), "s.toml");
    const auto runs = expand(m);
    ASSERT_EQ(runs.size(), 1u) << k.name;
    EXPECT_EQ(k.starts_from_ground, from_ground.count(k.name) == 1) << k.name;
    EXPECT_EQ(k.settles_under_gravity, k.name != "biaxial") << k.name;
    EXPECT_FALSE(k.columns().empty()) << k.name;
    EXPECT_GT(k.run_time(runs[0].params), 0.0) << k.name;
    EXPECT_TRUE(static_cast<bool>(k.run)) << k.name;
  }
  EXPECT_EQ(names, (std::set<std::string>{"consolidation", "cutting", "repose", "biaxial"}));
  EXPECT_EQ(findScenario("digging"), nullptr);
  try {
    scenarioKind("digging");
    ADD_FAILURE() << "digging accepted";
  } catch (const std::invalid_argument& e) {
    for (const auto& n : names) EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << e.what();
  }
}

TEST(ManifestDocs, ReadmeTableIsTheParameterTable) {
  // manifests/README.md shows `regolith parameters`; a parameter added without its line fails.
  std::ifstream in(std::string(REGOLITH_SOURCE_DIR) + "/manifests/README.md");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find(parameterTableMarkdown()), std::string::npos)
      << "regenerate the table: build/bin/regolith parameters";
}

TEST(ManifestDocs, EveryShippedManifestIsValid) {
  // A shipped study that no longer parses (a renamed key, a value out of range) fails here,
  // not in a user's first run.
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(std::string(REGOLITH_SOURCE_DIR) + "/manifests")) {
    if (f.path().extension() != ".toml") continue;
    ++n;
    try {
      const Manifest m = loadManifest(f.path().string());
      EXPECT_FALSE(expand(m).empty()) << f.path();
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GE(n, 8);
}

TEST(Manifest, GravityMayNameABodyAndResolvesToItsFactor) {
  const std::string head = "schema = 1\n[study]\nname = \"b\"\nscenario = \"consolidation\"\nroot_seed = 1\n[sweep]\n";
  const auto runs = expand(parseManifest(head + "gravity = [\"moon\", \"mars\", \"earth\", 0.5]\n", "b.toml"));
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_DOUBLE_EQ(getReal(runs[0].params, "run.gravity"), 1.62 / 9.8);
  EXPECT_DOUBLE_EQ(getReal(runs[1].params, "run.gravity"), 3.71 / 9.8);
  EXPECT_EQ(getReal(runs[2].params, "run.gravity"), 1.0);
  // A body and its factor written as a number are the same run.
  const auto numeric = expand(parseManifest(head + fmt::format("gravity = [{:.17g}]\n", 1.62 / 9.8), "b.toml"));
  EXPECT_EQ(numeric[0].id, runs[0].id);
  EXPECT_EQ(bodyOfGravityFactor(1.62 / 9.8), std::optional<std::string>("moon"));
  EXPECT_EQ(bodyOfGravityFactor(0.5), std::nullopt);
  expectError(head + "gravity = [\"pluto\"]\n", 7, "sweep.gravity", "not a known body (mercury, venus, earth, moon");
}

TEST(Manifest, AGroundThatCannotSettleInItsTimeLimitIsRefused) {
  const std::string head = "schema = 1\n[study]\nname = \"b\"\nscenario = \"cutting\"\nroot_seed = 1\n[sweep]\n"
                           "gravity = [\"phobos\"]\n";
  // On Phobos (0.0057 m/s^2) the 0.15 m ground's top needs 7.25 s to fall its height; the
  // consolidation stops 1 s (the ramp) + 3 s (max_time) after it starts.
  try {
    expand(parseManifest(head, "test.toml"));
    ADD_FAILURE() << "a Phobos ground with a 3 s limit was accepted";
  } catch (const ManifestError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("test.toml:7: sweep.gravity", 0), 0u) << msg;
    EXPECT_NE(msg.find("(phobos)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("set consolidation.max_time above 6.25 s"), std::string::npos) << msg;
  }
  EXPECT_NO_THROW(expand(parseManifest(head + "[consolidation]\nmax_time = 6.5\n", "test.toml")));
  // The Moon's ground falls in 0.43 s: well inside the default limit. A biaxial sample is held
  // by its walls and does not settle under gravity at all.
  EXPECT_NO_THROW(expand(parseManifest(
      "schema = 1\n[study]\nname = \"b\"\nscenario = \"cutting\"\nroot_seed = 1\n[sweep]\ngravity = [\"moon\"]\n",
      "test.toml")));
  EXPECT_NO_THROW(expand(parseManifest(
      "schema = 1\n[study]\nname = \"b\"\nscenario = \"biaxial\"\nroot_seed = 1\n[sweep]\ngravity = [\"phobos\"]\n",
      "test.toml")));
}
