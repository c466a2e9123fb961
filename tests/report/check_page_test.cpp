// check.html's structure (report/check_page.hpp) without a browser: every gait and reason is there, the limits
// table has the envelope's peaks, a study adds the margins, and every user-supplied string is escaped.
#include "seareq/report/check_page.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <utility>
#include <vector>

#include "seareq/core/units.hpp"
#include "seareq/report/svg.hpp"
#include "support/files.hpp"
#include "support/small_study.hpp"

namespace seareq::report {
namespace {

using test::count_of;

struct Checked {
  sim::ActuatorSet set;
  study::CheckResult result;
};
const Checked& checked() {
  static const Checked c = [] {
    Checked out;
    const actuator::SeaParams sea{hz_to_rad_s(35.0), 0.65, 100.0, 5.0};
    out.set = sim::paper_actuators(sea, sea);
    out.set.joints[1].parametric.limits = {6.0, 15.0, 0.05};
    out.result = study::run_check(test::small_paper_study(20), out.set);
    return out;
  }();
  return c;
}

TEST(CheckPage, HoldsEveryGaitReasonAndLimit) {
  const Checked& c = checked();
  ASSERT_GT(c.result.n_gaits, 0);
  ASSERT_LT(c.result.n_pass, c.result.n_gaits) << "the limits should fail some gaits";
  const std::string html = check_html(c.result, c.set, std::nullopt, {"knee.toml", "", {}});
  const auto n = static_cast<std::size_t>(c.result.n_gaits);
  EXPECT_EQ(count_of(html, "<circle class=\"gait "), n);
  EXPECT_EQ(count_of(html, "<tr class=\"gait"), n);
  EXPECT_EQ(count_of(html, "<tr class=\"gait fail\""), n - static_cast<std::size_t>(c.result.n_pass));
  EXPECT_EQ(count_of(html, "<tr class=\"reason\""), c.result.reason_counts.size());
  for (const auto& [reason, gaits] : c.result.reason_counts)
    EXPECT_NE(html.find("data-reason=\"" + reason + "\" data-count=\"" + std::to_string(gaits) + "\""), std::string::npos)
        << reason;
  EXPECT_NE(html.find(escape(study::check_verdict(c.result))), std::string::npos);  // ">" is "&gt;" there
  EXPECT_NE(html.find("<p id=\"verdict\" class=\"verdict fail\">"), std::string::npos);
  // The knee's peak motor torque against its 6 N·m limit, with the envelope's own value.
  const study::ActuatorEnvelope env = study::actuator_envelope(c.result.gaits);
  EXPECT_NE(html.find("data-joint=\"knee\" data-quantity=\"motor_torque\" data-peak=\"" +
                      attr(env.max[1].peak_motor_torque_nm) + "\" data-limit=\"6\""),
            std::string::npos);
  EXPECT_NE(html.find("id=\"no-margin\""), std::string::npos);
  EXPECT_EQ(count_of(html, "<script"), 0u);
  EXPECT_EQ(count_of(html, "<link"), 0u);
}

// The operating-point figure: per SEA joint (ankle and knee; the hip is ideal) a point per gait at its peaks, and
// the knee's limits (6 N·m, a line to 15 rad/s) as the torque they allow at each speed; the ankle has none. The
// line's ends are read back through the panel's frame: τp at rest, 0 from ω0 on.
TEST(CheckPage, TheOperatingFigureShowsEachGaitsPeaksAgainstTheLimitsLine) {
  const Checked& c = checked();
  const std::string html = check_html(c.result, c.set, std::nullopt, {"knee.toml", "", {}});
  const auto n = static_cast<std::size_t>(c.result.n_gaits);
  EXPECT_EQ(count_of(html, "<circle class=\"operating pass\" data-joint=\"knee\"") +
                count_of(html, "<circle class=\"operating fail\" data-joint=\"knee\""),
            n);
  EXPECT_EQ(count_of(html, "data-joint=\"ankle\" data-id="), n);
  EXPECT_EQ(count_of(html, "data-joint=\"hip\" data-id="), 0u);
  const study::GaitCheck& g = c.result.gaits.front();
  EXPECT_NE(html.find("data-joint=\"knee\" data-id=\"" + std::to_string(g.id) + "\" data-speed-rad-s=\"" +
                      attr(g.usage[1].peak_motor_speed_rad_s) + "\" data-torque-nm=\"" +
                      attr(g.usage[1].peak_motor_torque_nm) + "\""),
            std::string::npos);
  EXPECT_EQ(count_of(html, "<polyline class=\"torque-speed-line given\" data-joint=\"knee\" data-peak-torque-nm=\"6\" "
                           "data-no-load-speed-rad-s=\"15\""),
            1u);
  EXPECT_EQ(count_of(html, "<polyline class=\"torque-speed-line given\""), 1u);  // none at the ankle
  // The knee's panel is the second: its frame spans x from 490 (420 + 70), 320 wide; y from 36, 220 high, with
  // torque 0 at the bottom. The line starts at the top of its range (τp at rest) and ends on the bottom (0 beyond ω0).
  const std::size_t at = html.find("points=\"", html.find("<polyline class=\"torque-speed-line given\"")) + 8;
  std::istringstream points(html.substr(at, html.find('"', at) - at));
  std::vector<std::pair<double, double>> xy;
  double x = 0.0, y = 0.0;
  char comma = 0;
  while (points >> x >> comma >> y) xy.emplace_back(x, y);
  ASSERT_EQ(xy.size(), 65u);
  EXPECT_NEAR(xy.front().first, 490.0, 0.05);
  EXPECT_NEAR(xy.back().first, 490.0 + 320.0, 0.05);
  EXPECT_NEAR(xy.back().second, 36.0 + 220.0, 0.05) << "no torque left at the end of the speed axis (beyond 15 rad/s)";
  EXPECT_LT(xy.front().second, 36.0 + 220.0 - 50.0) << "6 N·m at rest";
  for (std::size_t k = 1; k < xy.size(); ++k) EXPECT_GE(xy[k].second, xy[k - 1].second) << "the line falls with speed";
  EXPECT_NE(html.find("<figcaption><b>Fig. 2.</b> The hip-height RMSE"), std::string::npos);
  // With ideal joints only there is no figure, and the RMSE figure is Fig. 1.
  sim::ActuatorSet ideal;
  const std::string none = check_html(c.result, ideal, std::nullopt, {"ideal.toml", "", {}});
  EXPECT_EQ(none.find("check-operating"), std::string::npos);
  EXPECT_NE(none.find("<figcaption><b>Fig. 1.</b> The hip-height RMSE"), std::string::npos);
}

TEST(CheckPage, AStudyAddsTheMarginsAndEverythingUserSuppliedIsEscaped) {
  const Checked& c = checked();
  io::StudyRequirements study;
  study.threshold_source = "study <b>dir</b> & 'x'";
  study.requirements = nlohmann::json::parse(R"({"omega_n_hz": {"min": 30.0}, "ks": {"max": 200.0}})");
  study::CheckResult result = c.result;
  result.threshold_source = study.threshold_source;
  result.reason_counts["<img src=x>"] = 1;
  CheckSources sources{"a<b>.toml", "c&d\".toml", {}};
  sources.lookup_margins.push_back({"IV", "omega_n_hz", "ks", "ωn_min", "knee <k>", 100.0, 35.0, 28.0, 1.25});
  const std::string html = check_html(result, c.set, study, sources);
  EXPECT_NE(html.find("<li class=\"lookup-margin\" data-round=\"IV\" data-param=\"omega_n_hz\" data-margin=\"1.25\" data-meets=\"true\">round "
                      "IV: knee &lt;k&gt;: ωn 35 against ωn_min 28 at its Ks = 100, margin 1.25 (meets it)</li>"),
            std::string::npos);
  EXPECT_EQ(html.find("<b>dir"), std::string::npos);
  EXPECT_NE(html.find("study &lt;b&gt;dir&lt;/b&gt; &amp; &#39;x&#39;"), std::string::npos);
  EXPECT_NE(html.find("a&lt;b&gt;.toml"), std::string::npos);
  EXPECT_NE(html.find("c&amp;d&quot;.toml"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  // ωn 35 Hz against ≥ 30 (margin 35/30), Ks 100 against ≤ 200 (margin 2), for ankle and knee.
  EXPECT_EQ(count_of(html, "<tr class=\"margin\""), 4u);
  EXPECT_NE(html.find("data-joint=\"knee\" data-param=\"omega_n_hz\" data-margin=\"1.16666"), std::string::npos);
  EXPECT_NE(html.find("data-joint=\"ankle\" data-param=\"ks\" data-margin=\"2\""), std::string::npos);
}

}  // namespace
}  // namespace seareq::report
