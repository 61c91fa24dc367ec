#include "app/stability_command.h"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "app/thread_option.h"
#include "sim/analysis/flat_stability.h"
#include "sim/scenario/scenario.h"

namespace sulci {

int stability_command(const StabilityOptions& o) {
  const char* who = "sulci stability";
  if (!(o.ratio >= 0.0 && o.ratio <= 1.0)) {
    std::fprintf(stderr, "%s: --ratio = %g is invalid: allowed 0 (plane strain) to 1 (equal)\n",
                 who, o.ratio);
    return 2;
  }
  if (!(o.tolerance >= 1e-7 && o.tolerance <= 0.1)) {
    std::fprintf(stderr, "%s: --tolerance = %g is invalid: allowed 1e-7 to 0.1\n", who,
                 o.tolerance);
    return 2;
  }
  if (!set_threads(o.threads, who)) return 2;
  try {
    Scenario s = load_scenario_file(o.scenario_path);
    apply_overrides(s, o.overrides);
    const auto start = std::chrono::steady_clock::now();
    FlatLayerStability f(s);
    if (!o.wave.empty()) {
      int mx = -1, my = -1;
      const char* const first = o.wave.data();
      const char* const last = first + o.wave.size();
      const auto x = std::from_chars(first, last, mx);
      const auto y = x.ec == std::errc() && x.ptr != last && *x.ptr == ','
                         ? std::from_chars(x.ptr + 1, last, my)
                         : std::from_chars_result{x.ptr, std::errc::invalid_argument};
      if (y.ec != std::errc() || y.ptr != last)
        throw ScenarioError("--wave \"" + o.wave +
                            "\" is invalid: allowed MX,MY, two whole numbers of waves along x "
                            "and y, e.g. 1,0");
      f.set_waves({{mx, my}});
    }
    const StabilityThreshold t = f.threshold(o.ratio, o.tolerance);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double ly_stable = 1.0 + o.ratio * (t.stable - 1.0);
    const double ly_unstable = 1.0 + o.ratio * (t.unstable - 1.0);
    std::printf(
        "{\"mesh\": [%lld, %lld, %lld], \"h_over_a\": %lld, \"K\": %g, \"ratio\": %g,\n"
        " \"stable_lambda_x\": %.6f, \"unstable_lambda_x\": %.6f,\n"
        " \"stable_lambda_x_sqrt_lambda_y\": %.6f, \"unstable_lambda_x_sqrt_lambda_y\": %.6f,\n"
        " \"lowest_mode\": {\"waves_x\": %d, \"waves_y\": %d, \"eigenvalue\": %.6g}, "
        "\"seconds\": %.1f}\n",
        static_cast<long long>(s.mesh.nx), static_cast<long long>(s.mesh.ny),
        static_cast<long long>(s.mesh.nz), static_cast<long long>(s.mesh.nz - 1), s.material.K,
        o.ratio, t.stable, t.unstable, t.stable * std::sqrt(ly_stable),
        t.unstable * std::sqrt(ly_unstable), t.mode.mx, t.mode.my, t.mode.eigenvalue, seconds);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  }
  return 0;
}

}  // namespace sulci
