// The key table (issue 17): docs/config.md is what it prints, key-path get/set with the loader's messages,
// and a property test: random configs drawn from the table round-trip exactly through to_toml and the loader.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/io/config.hpp"
#include "seareq/io/config_schema.hpp"
#include "support/sanitized.hpp"

namespace seareq::io {
namespace {

// A key path with its "[]" made element k ("rounds[].name" → "rounds[2].name"). Built by appending: GCC 12 warns
// wrongly (-Wrestrict, its bug 105329) on `"[" + std::to_string(k)` once inlined deeply enough, as in a unity build.
std::string element_path(const std::string& path, int k) {
  const std::size_t at = path.find("[]");
  return path.substr(0, at).append("[").append(std::to_string(k)).append("]").append(path.substr(at + 2));
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ConfigSchema, CheckedInDocsAreWhatTheTablePrints) {
  const std::string docs = read_text(SEAREQ_TEST_DATA_DIR "/../../docs/config.md");
  EXPECT_EQ(docs, config_markdown()) << "regenerate with: build/release/seareq config --markdown > docs/config.md";
}

TEST(ConfigSchema, EveryKeyIsDocumentedWithAUniquePath) {
  std::set<std::string> paths;
  const std::string docs = config_markdown();
  for (const ConfigKey& key : config_keys()) {
    EXPECT_TRUE(paths.insert(key.path).second) << key.path;
    EXPECT_FALSE(key.doc.empty()) << key.path;
    EXPECT_EQ(find_key(key.path), &key);
    const std::string leaf = key.path.substr(key.path.rfind('.') + 1);
    EXPECT_NE(docs.find(leaf), std::string::npos) << key.path;
    if (key.type == KeyType::choice) {
      EXPECT_FALSE(key.choices.empty()) << key.path;
    }
  }
  EXPECT_GE(paths.size(), 70u);
}

TEST(ConfigSchema, PaperStudyIsWithinEveryRange) {
  // Every default value passes its own key's check (set() of the value it already has).
  study::StudyConfig c = study::paper_study();
  for (const ConfigKey& key : config_keys()) {
    if (key.type == KeyType::table || key.type == KeyType::table_array) continue;
    const bool element = key.path.find("[]") != std::string::npos;
    const int count = !element ? 1 : key.path.starts_with("rounds") ? 3 : 3;
    for (int k = 0; k < count; ++k) {
      std::string path = key.path;
      if (element) path = element_path(path, k);
      const ConfigValue v = get(c, path);
      if (std::holds_alternative<std::monostate>(v)) continue;
      EXPECT_NO_THROW(set(c, path, v)) << path;
    }
  }
  EXPECT_EQ(to_toml(c), to_toml(study::paper_study()));
}

// Bounded work (issue 12): every numeric key has a finite range, so no accepted value can make one trial
// unbounded in time or memory (a key whose range depends on another, bounds_at, is bounded there).
TEST(ConfigSchema, EveryNumericKeyHasAFiniteRange) {
  for (const ConfigKey& key : config_keys()) {
    if (key.type != KeyType::number && key.type != KeyType::integer && key.type != KeyType::range) continue;
    if (key.bounds_at != nullptr) continue;
    EXPECT_TRUE(std::isfinite(key.bounds.lo) && std::isfinite(key.bounds.hi)) << key.path;
  }
}

TEST(ConfigSchema, RoundAxesAndTheirDirections) {
  ASSERT_EQ(round_axes().size(), 4u);
  EXPECT_EQ(round_axis(study::SeaParam::omega_n).key, "omega_n_hz");
  EXPECT_EQ(round_axis(study::SeaParam::ks).demanding, study::Demanding::lower);
  for (const RoundAxis& a : round_axes()) {
    EXPECT_EQ(study::key_of(a.param), a.key);
    EXPECT_EQ(a.demanding, study::paper_study().demanding[static_cast<int>(a.param)]);  // the [requirements] default
    EXPECT_TRUE(std::isfinite(a.bounds.hi)) << a.key;                                 // bounded work
  }
}

TEST(ConfigGetSet, ReadsAndWritesByKeyPath) {
  study::StudyConfig c = study::paper_study();
  EXPECT_EQ(std::get<std::int64_t>(get(c, "sampling.n")), 300);
  EXPECT_EQ(std::get<std::string>(get(c, "sampling.method")), "ihs");
  EXPECT_EQ(std::get<double>(get(c, "robot.links[0].mass_kg")), 0.5);
  EXPECT_EQ(std::get<std::string>(get(c, "rounds[1].x.min")), "I");
  EXPECT_EQ(std::get<double>(get(c, "rounds[0].fixed.ks")), 100.0);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(get(c, "rounds[0].fixed.xi")));  // swept there
  EXPECT_EQ((std::get<std::array<double, 2>>(get(c, "slip.box.u_m_s"))), (std::array<double, 2>{1.5, 3.0}));

  set(c, "robot.links[0].mass_kg", 0.6);
  EXPECT_EQ(c.leg.chain.links[0].mass_kg, 0.6);
  EXPECT_EQ(c.leg.chain.total_mass_kg(), 3.0 + 0.6 + 0.5 + 0.5);  // the chain is rebuilt
  set(c, "sampling.method", std::string("lhs"));
  EXPECT_EQ(c.sampling.method, sampling::SamplingMethod::lhs);
  set(c, "robot.min_fold_deg", std::int64_t{12});  // a number key takes an integer
  EXPECT_EQ(std::get<leg::Pantograph>(c.leg.posture).min_fold_rad, deg_to_rad(12.0));
  // Several keys at once: round I sweeps ks × rho instead, with omega_n_hz and xi fixed.
  const std::vector<std::pair<std::string, ConfigValue>> swap{
      {"rounds[0].x.param", std::string("ks")}, {"rounds[0].x.min", 10.0}, {"rounds[0].x.max", 500.0},
      {"rounds[0].y.param", std::string("rho")}, {"rounds[0].y.min", 1.0}, {"rounds[0].y.max", 10.0},
      {"rounds[0].fixed.omega_n_hz", 30.0}, {"rounds[0].fixed.xi", 0.7}};
  set(c, swap);
  EXPECT_EQ(c.rounds[0].fixed[0].param, study::SeaParam::omega_n);
  EXPECT_EQ(c.rounds[0].fixed[1].value.value, 0.7);
  // What is set survives a round trip through the file.
  EXPECT_EQ(to_toml(load_config_text(to_toml(c), "c.toml")), to_toml(c));
}

std::string set_error(study::StudyConfig& c, const std::string& path, const ConfigValue& v) {
  const std::string before = to_toml(c);
  try {
    set(c, path, v);
  } catch (const InputError& e) {
    EXPECT_EQ(to_toml(c), before) << "a refused set() leaves the config unchanged";
    return e.what();
  }
  return "";
}

TEST(ConfigGetSet, RefusesWithTheLoadersMessages) {
  study::StudyConfig c = study::paper_study();
  EXPECT_EQ(set_error(c, "robot.body_mass_kg", -3.0),
            "key 'robot.body_mass_kg': -3 is out of range; expected a finite number > 0 and in [0.001, 1000]");
  EXPECT_EQ(set_error(c, "sampling.n", 2.5), "key 'sampling.n': a float is not an integer; expected an integer in [2, 1000000]");
  EXPECT_EQ(set_error(c, "sampling.n", std::int64_t{30000}),
            "key 'sampling.n': 30000 is too large for IHS; expected at most 22360 with method = \"ihs\" (or method = \"lhs\" or "
            "\"sobol\")");
  EXPECT_EQ(set_error(c, "sea.initial", std::string("hot")),
            "key 'sea.initial': unknown value \"hot\"; expected \"steady\" or \"unloaded\"");
  EXPECT_EQ(set_error(c, "slip.box.l0_m", std::array<double, 2>{0.4, 0.35}),
            "key 'slip.box.l0_m': min 0.4 is not below max 0.35; expected [min, max] with min < max, each a finite "
            "number > 0 and in [0.001, 15]");
  EXPECT_EQ(set_error(c, "robot.links[1].com_offset_m", 0.6),
            "key 'robot.links[1].com_offset_m': 0.6 is out of range; expected a number in [-length_m, 2 length_m] "
            "with length_m = 0.25");
  EXPECT_EQ(set_error(c, "rounds[0].name", std::string("a/b")),
            "key 'rounds[0].name': \"a/b\" has a character other than A-Z, a-z, 0-9, _ and -; expected a round name "
            "of 1 to 64 characters A-Z, a-z, 0-9, _ or -");
  EXPECT_NE(set_error(c, "rounds[0].name", std::string("II"))
                .find("key 'rounds[1].name': a second round named \"II\"; expected a name no other round has"),
            std::string::npos);
  EXPECT_EQ(set_error(c, "rounds[0].fixed.xi", 0.5),
            "key 'rounds[0].fixed.xi': the parameter is also swept; expected the two parameters not swept");
  EXPECT_EQ(set_error(c, "rounds[0].x.min", std::string("III")),
            "key 'rounds[0].x.min': round \"III\" comes later; expected a number or the name of an earlier round");
  EXPECT_EQ(set_error(c, "rounds[0].x.min", 2000.0),
            "key 'rounds[0].x.min': 2000 is out of range; expected a finite number > 0 and <= 1000");
  EXPECT_EQ(set_error(c, "integration.initial_step_s", 0.05),
            "key 'integration.initial_step_s': 0.05 exceeds max_step_s = 0.01; expected initial_step_s <= max_step_s");
  // A path that names nothing: the loader's message for a file with that key, without its position.
  const auto loaded = [](const std::string& text) {
    try {
      io::load_config_text(text, "f");
    } catch (const InputError& e) {
      const std::string m = e.what();
      return m.substr(m.find("key '"), m.find('\n') - m.find("key '"));  // its first problem
    }
    return std::string("(loaded)");
  };
  EXPECT_EQ(set_error(c, "sampling.nn", std::int64_t{3}), loaded("[sampling]\nnn = 3\n"));
  EXPECT_EQ(set_error(c, "sampling2.n", std::int64_t{3}), loaded("[sampling2]\nn = 3\n"));
  EXPECT_EQ(set_error(c, "rounds[0].x.nope", 1.0), loaded("[[rounds]]\nname = \"A\"\nx = { nope = 1.0 }\n"));
  EXPECT_EQ(set_error(c, "robot.links[3].mass_kg", 1.0),
            "key 'robot.links[3]': no such element; expected an index below 3, the number of [[robot.links]] tables");
  EXPECT_NE(set_error(c, "rounds[2].criterion.value", 0.01).find("key 'rounds[2].criterion.value': not used by "
                                                                  "rmse_of_round"), std::string::npos);
}

TEST(ConfigGetSet, PathKindsAndChildren) {
  const study::StudyConfig c = study::paper_study();
  EXPECT_EQ(path_kind(c, "sampling.n"), PathKind::value);
  EXPECT_EQ(path_kind(c, "slip.box"), PathKind::table);
  EXPECT_EQ(path_kind(c, ""), PathKind::table);
  EXPECT_EQ(path_kind(c, "robot.links"), PathKind::table_array);
  EXPECT_EQ(path_kind(c, "robot.links[2]"), PathKind::table);
  EXPECT_EQ(path_kind(c, "rounds[0].x"), PathKind::table);
  EXPECT_EQ(path_kind(c, "rounds[0].x.min"), PathKind::value);
  EXPECT_EQ(std::get<std::int64_t>(get(c, "rounds")), static_cast<std::int64_t>(c.rounds.size()));
  const auto message = [&](const char* path) {
    try {
      path_kind(c, path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message("robot.links.mass_kg"),
            "key 'robot.links.mass_kg': robot.links is a table array; expected robot.links[INDEX].mass_kg, INDEX from 0");
  EXPECT_EQ(message("sampling.n.x"), "key 'sampling.n.x': sampling.n is a value, not a table; expected a key path "
                                     "that ends there");
  EXPECT_EQ(message("sampling[0]"), "key 'sampling[0]': sampling is not a table array; expected sampling without an index");
  EXPECT_EQ(message("rounds[x]"), "key 'rounds[x]': not an index; expected rounds[INDEX], INDEX an integer from 0");
  EXPECT_EQ(children_of("robot.links[]"),
            (std::vector<std::string>{"length_m", "mass_kg", "com_offset_m", "com_lateral_m", "inertia_kg_m2"}));
  EXPECT_EQ(table_path_of("rounds[1].x.min"), "rounds[].x.min");
  EXPECT_EQ(expected_at(c, "sampling.n"), "an integer in [2, 1000000]");
}

// ---- The property test: random configs from the table, load → write → load. ----

// A random value allowed by `b`, often at or next to an end (subnormals included when 0 is an open end).
double draw_number(const Bounds& b, std::mt19937_64& rng) {
  const double lo = std::isfinite(b.lo) ? b.lo : -1e6, hi = std::isfinite(b.hi) ? b.hi : 1e6;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double v;
  switch (rng() % 6) {
    case 0: v = b.lo_open ? std::nextafter(lo, hi) : lo; break;
    case 1: v = b.hi_open ? std::nextafter(hi, lo) : hi; break;
    case 2: v = lo == 0.0 ? std::numeric_limits<double>::denorm_min() * static_cast<double>(1 + rng() % 1000) : lo; break;
    case 3: v = lo + (hi - lo) * u(rng) * u(rng) * u(rng); break;  // towards the low end, many digits
    default: v = lo + (hi - lo) * u(rng);
  }
  return b.contains(v) ? v : lo + (hi - lo) / 2.0;
}

std::string draw_string(std::mt19937_64& rng, bool name) {
  static const std::string safe = "ABCXYZabcxyz0189_-";
  std::string s;
  const std::size_t n = 1 + rng() % (name ? 64 : 12);
  for (std::size_t i = 0; i < n; ++i) {
    if (name) s += safe[rng() % safe.size()];
    else s += static_cast<char>(rng() % 4 == 0 ? rng() % 0x20 : (rng() % 3 == 0 ? 0x7f : 0x20 + rng() % 0x5f));
  }
  return s;
}

// The bounds a key has in `c`: a round end's are its parameter's, a criterion value's (0, 1) (either kind).
Bounds bounds_in(const ConfigKey& key, const study::StudyConfig& c, const std::string& path) {
  if (key.bounds_at == nullptr) return key.bounds;
  if (path.ends_with(".min") || path.ends_with(".max")) {
    const std::string param = std::get<std::string>(get(c, path.substr(0, path.rfind('.')) + ".param"));
    for (const RoundAxis& a : round_axes())
      if (a.key == param) return a.bounds;
  }
  return {0.0, 1.0, true, true};
}

ConfigValue draw_value(const ConfigKey& key, const study::StudyConfig& c, const std::string& path,
                       std::mt19937_64& rng) {
  switch (key.type) {
    case KeyType::number:
    case KeyType::number_or_round: return draw_number(bounds_in(key, c, path), rng);
    case KeyType::integer: {
      const auto lo = static_cast<std::int64_t>(key.bounds.lo), hi = static_cast<std::int64_t>(key.bounds.hi);
      return rng() % 3 == 0 ? (rng() % 2 ? lo : hi) : lo + static_cast<std::int64_t>(rng() % (hi - lo + 1));
    }
    case KeyType::boolean: return rng() % 2 == 0;
    case KeyType::choice: return std::string(key.choices[rng() % key.choices.size()]);
    case KeyType::string: return draw_string(rng, key.path.ends_with(".name"));
    case KeyType::range: {
      double a = draw_number(key.bounds, rng), b = draw_number(key.bounds, rng);
      if (a > b) std::swap(a, b);
      if (a == b) return get(c, path);
      return std::array<double, 2>{a, b};
    }
    default: return std::monostate{};
  }
}

TEST(ConfigProperty, RandomConfigsRoundTripExactly) {
  // A fixed seed (the suite is deterministic); SEAREQ_PROPERTY_SEED explores others.
  const char* other = std::getenv("SEAREQ_PROPERTY_SEED");
  const std::uint64_t seed = other != nullptr ? std::strtoull(other, nullptr, 10) : 20261215;
  std::printf("ConfigProperty seed: %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 rng(seed);
  int accepted = 0;
  // Each config costs ~50 ms (~170 set() calls, each re-checking every key as a loaded file is checked): 200 in
  // release, 30 under the sanitizers (2.3 s each there at load 7: every refused draw throws, and exceptions are
  // slow under the sanitizers).
  const int trials = test::case_count(200, 30);
  for (int trial = 0; trial < trials; ++trial) {
    study::StudyConfig c = study::paper_study();
    for (const ConfigKey& key : config_keys()) {
      if (key.type == KeyType::table || key.type == KeyType::table_array || rng() % 3 == 0) continue;
      const bool element = key.path.find("[]") != std::string::npos;
      const int k = !element ? -1 : static_cast<int>(rng() % 3);
      std::string path = key.path;
      if (element) path = element_path(path, k);
      try {
        set(c, path, draw_value(key, c, path, rng));
        ++accepted;
      } catch (const InputError&) {
        // refused with the other keys' values (e.g. min above max): a valid config still
      }
    }
    const std::string text = to_toml(c);
    study::StudyConfig back;
    ASSERT_NO_THROW(back = load_config_text(text, "random.toml")) << "trial " << trial << ":\n" << text;
    ASSERT_EQ(to_toml(back), text) << "trial " << trial;
    // Field by field, bit for bit, through the table's getters and the structs.
    for (const ConfigKey& key : config_keys()) {
      if (key.type == KeyType::table) continue;
      const bool element = key.path.find("[]") != std::string::npos;
      for (int k = 0; k < (element ? 3 : 1); ++k) {
        std::string path = key.path;
        if (element) path = element_path(path, k);
        const ConfigValue a = get(c, path), b = get(back, path);
        if (const auto* d = std::get_if<double>(&a)) {
          ASSERT_TRUE(std::holds_alternative<double>(b)) << path;
          EXPECT_EQ(std::bit_cast<std::uint64_t>(*d), std::bit_cast<std::uint64_t>(std::get<double>(b))) << path;
        } else {
          EXPECT_EQ(a, b) << path;
        }
      }
    }
    EXPECT_EQ(back.leg.posture.index(), c.leg.posture.index());
    EXPECT_EQ(leg::min_fold_rad_of(back.leg.posture), leg::min_fold_rad_of(c.leg.posture));
    EXPECT_EQ(back.leg.chain.three()->coupling, c.leg.chain.three()->coupling);
    EXPECT_EQ(back.output_dir, c.output_dir);
  }
  EXPECT_GT(accepted, trials * 20);  // most draws are valid: the test explores the space, not the defaults
}

}  // namespace
}  // namespace seareq::io
