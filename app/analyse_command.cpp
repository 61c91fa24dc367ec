#include "app/analyse_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/morphology_output.h"
#include "app/output_folder.h"
#include "common/atomic_file.h"
#include "common/png_image.h"
#include "render/colormap.h"
#include "sim/analysis/sulcus_analysis.h"
#include "sim/analysis/sulcus_morphology.h"
#include "sim/analysis/surface_analysis.h"
#include "sim/core/homogeneous_state.h"
#include "sim/io/checkpoint.h"

namespace sulci {

int analyse_command(const AnalyseOptions& o) {
  const char* who = "sulci analyse";
  if (o.map_scale < 1 || o.map_scale > 64) {
    std::fprintf(stderr, "%s: --map-scale = %d is invalid: allowed 1 to 64\n", who, o.map_scale);
    return 2;
  }
  // -1 (the default) is mid-box; a given value must be a finite one in the box.
  if (!std::isfinite(o.profile_y) || (o.profile_y < 0 && o.profile_y != -1.0)) {
    std::fprintf(stderr, "%s: --profile-y = %g is invalid: allowed 0 to the box's width in h\n",
                 who, o.profile_y);
    return 2;
  }
  try {
    const Checkpoint c = load_checkpoint(o.checkpoint);
    Simulation sim(c.scenario);
    sim.restore(c.state);
    const Diagnostics d = measure_state(sim);
    const TetMesh& m = sim.mesh();
    const double h = (m.nz - 1) * m.a;
    if (o.profile_y * h > m.box_y) {
      std::fprintf(stderr,
                   "%s: --profile-y = %g is invalid: allowed 0 to %g (the box's width in h)\n", who,
                   o.profile_y, m.box_y / h);
      return 2;
    }
    prepare_output_folder(o.out_dir, o.force,
                          {{"analysis.json", "profile.csv", "energy_map.csv", "energy_map.png",
                            "energy_depth.csv", "skeleton.png"},
                           {},
                           false});
    char buf[512];

    const double spacing = dominant_spacing(sim), anisotropy = surface_anisotropy(sim);
    std::snprintf(
        buf, sizeof buf,
        "{\n  \"step\": %lld,\n  \"lambda_x\": %.17g,\n  \"lambda_y\": %.17g,\n  \"energy_ratio\": "
        "%.17g,\n"
        "  \"contacts\": %lld,\n  \"sulci_I\": %d,\n  \"sulci_Y\": %d,\n  \"networks\": %d,\n"
        "  \"junctions\": %d,\n  \"spacing_over_h\": %.6g,\n  \"anisotropy\": %.6g,\n",
        static_cast<long long>(d.step), d.lambda_x, d.lambda_y, d.energy / d.energy_ref,
        static_cast<long long>(d.contacts), d.sulci.I, d.sulci.Y, d.sulci.networks,
        d.sulci.junctions, spacing, anisotropy);
    // The morphology of the same skeleton the counts come from.
    const std::vector<std::uint8_t> mask = sulcus_mask(sim);
    const SulcusAnalysis skeleton = analyse_sulci(mask, m.nx, m.ny);
    const double cell_x = m.box_x / m.nx, cell_y = m.box_y / m.ny;
    const SulcusMorphology morphology = measure_morphology(skeleton, m.nx, m.ny, cell_x, cell_y);
    write_file_atomically(
        o.out_dir + "/analysis.json",
        std::string(buf) + "  \"morphology\": " + morphology_json(morphology, h) + "\n}\n");
    write_png(o.out_dir + "/skeleton.png",
              skeleton_image(mask, skeleton, morphology, m.nx, m.ny, o.map_scale));

    const double y = o.profile_y < 0 ? 0.5 * m.box_y : o.profile_y * h;
    std::string profile = "x_over_h,z_over_h\n";
    for (const ProfilePoint& p : surface_profile(sim, y)) {
      std::snprintf(buf, sizeof buf, "%.9g,%.9g\n", p.x / h, p.z / h);
      profile += buf;
    }
    write_file_atomically(o.out_dir + "/profile.csv", profile);

    // The map, also as an image: one cell per column, lowest to highest
    // density on Sulci's colormap, rows top-down with y up.
    const auto map = column_energy_map(sim);
    const double w_hom = homogeneous_energy_density(sim.material(), d.lambda_x, d.lambda_y);
    std::string csv = "i,j,x_over_h,y_over_h,energy_density,over_homogeneous\n";
    for (int j = 0; j < m.ny; ++j)
      for (int i = 0; i < m.nx; ++i) {
        const double w = map[std::size_t(j) * m.nx + i];
        std::snprintf(buf, sizeof buf, "%d,%d,%.6g,%.6g,%.9g,%.9g\n", i, j, (i + 0.5) * m.dx / h,
                      (j + 0.5) * m.dy / h, w, w / w_hom);
        csv += buf;
      }
    write_file_atomically(o.out_dir + "/energy_map.csv", csv);
    const auto [lo, hi] = std::minmax_element(map.begin(), map.end());
    RgbaImage img;
    img.width = m.nx * o.map_scale;
    img.height = m.ny * o.map_scale;
    img.pixels.resize(std::size_t(img.width) * img.height * 4);
    for (int py = 0; py < img.height; ++py)
      for (int px = 0; px < img.width; ++px) {
        const int i = px / o.map_scale, j = m.ny - 1 - py / o.map_scale;
        const double t = *hi > *lo ? (map[std::size_t(j) * m.nx + i] - *lo) / (*hi - *lo) : 0.5;
        const Rgb8 color = colormap_color(t);
        std::uint8_t* p = &img.pixels[(std::size_t(py) * img.width + px) * 4];
        p[0] = color.r;
        p[1] = color.g;
        p[2] = color.b;
        p[3] = 255;
      }
    write_png(o.out_dir + "/energy_map.png", img);

    std::string depth = "layer,depth_over_h,energy_density,over_homogeneous\n";
    const auto layers = layer_energy_profile(sim);
    for (std::size_t k = 0; k < layers.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%zu,%.6g,%.9g,%.9g\n", k, (m.nz - 1.5 - double(k)) * m.a / h,
                    layers[k], layers[k] / w_hom);
      depth += buf;
    }
    write_file_atomically(o.out_dir + "/energy_depth.csv", depth);
    std::fprintf(stderr,
                 "%s: step %lld, U/U_ref %.6f, %d I, %d Y, %d networks, %d junctions, spacing %.3g "
                 "h, anisotropy %.2f; "
                 "files in %s/\n",
                 who, static_cast<long long>(d.step), d.energy / d.energy_ref, d.sulci.I, d.sulci.Y,
                 d.sulci.networks, d.sulci.junctions, spacing, anisotropy, o.out_dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  }
  return 0;
}

}  // namespace sulci
