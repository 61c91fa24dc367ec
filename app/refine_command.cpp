#include "app/refine_command.h"

#include <cstdio>
#include <filesystem>

#include "common/atomic_file.h"
#include "sim/contact/surface_intersections.h"
#include "sim/io/checkpoint.h"
#include "sim/mesh/layer_mesh.h"
#include "sim/mesh/state_refinement.h"

namespace sulci {

namespace {

// The factor as typed: a plain decimal integer from 2 to 4.
bool parse_factor(const std::string& text, int* factor) {
  if (text.size() != 1 || text[0] < '0' || text[0] > '9') return false;
  *factor = text[0] - '0';
  return *factor >= kMinRefineFactor && *factor <= kMaxRefineFactor;
}

}  // namespace

int refine_command(const RefineOptions& o) {
  const char* who = "sulci refine";
  int factor = 0;
  if (!parse_factor(o.factor, &factor)) {
    std::fprintf(stderr, "%s: --factor = \"%s\" is invalid: allowed an integer from %d to %d\n",
                 who, o.factor.c_str(), kMinRefineFactor, kMaxRefineFactor);
    return 2;
  }
  std::error_code ec;
  if (std::filesystem::equivalent(o.checkpoint, o.out, ec)) {
    std::fprintf(stderr,
                 "%s: --out %s is the input checkpoint; it is never replaced: write elsewhere\n",
                 who, o.out.c_str());
    return 2;
  }
  try {
    // Not over any file that is not a checkpoint, and over one only with --force.
    check_replaceable(o.out, kCheckpointSignature, "a Sulci checkpoint");
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 4;
  }
  if (!o.force && std::filesystem::exists(std::filesystem::symlink_status(o.out, ec))) {
    std::fprintf(stderr,
                 "%s: \"%s\" already exists; choose another --out or pass --force to replace it\n",
                 who, o.out.c_str());
    return 2;
  }
  Checkpoint c;
  Scenario fine_scenario;
  std::vector<double> x;
  TetMesh fine;
  try {
    c = load_checkpoint(o.checkpoint);
    // The new scenario starts where the state stands: its stretch.
    Scenario coarse_scenario = c.scenario;
    coarse_scenario.load.lambda_x = c.state.lambda_x;
    coarse_scenario.load.lambda_y = c.state.lambda_y;
    fine_scenario = refined_scenario(coarse_scenario, factor, available_memory_bytes());
    const TetMesh coarse = build_layer_mesh(c.scenario.mesh);
    fine = build_layer_mesh(fine_scenario.mesh);
    x = refine_positions(coarse, c.state.x, fine);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 2;
  }
  const std::int64_t inverted = count_inverted_elements(fine, x.data());
  const std::int64_t crossings = count_surface_intersections(fine, x.data());
  if (inverted || crossings) {
    // Factors 2 and 4 split elements across the old ones' faces, which a
    // sharp fold can turn inside out; factor 3 nests a rect lattice's.
    std::fprintf(stderr,
                 "%s: the refined state of %s has %lld inverted elements and %lld pairs of "
                 "surface triangles that meet; allowed: none. A state this folded does not carry "
                 "onto this lattice%s; or refine an earlier, smoother state\n",
                 who, o.checkpoint.c_str(), static_cast<long long>(inverted),
                 static_cast<long long>(crossings),
                 c.scenario.mesh.kind == MeshKind::kRect && factor != 3
                     ? ": try --factor 3, whose elements lie inside the old ones"
                     : "");
    return 2;
  }
  // A new state of the fine lattice: step 0, at rest, the full time step,
  // no protocol progress or mold; only positions and stretch carry over.
  DynamicState state;
  state.lambda_x = c.state.lambda_x;
  state.lambda_y = c.state.lambda_y;
  state.x = std::move(x);
  state.v.assign(state.x.size(), 0.0);
  try {
    write_file_atomically(o.out, encode_checkpoint(fine_scenario, state));
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: %s\n", who, e.what());
    return 4;
  }
  const MeshSpec& m = fine_scenario.mesh;
  std::fprintf(stderr,
               "%s: wrote %s: %lld x %lld x %lld nodes, a = %g (factor %d), step 0 at lambda = "
               "(%g, %g)\n",
               who, o.out.c_str(), static_cast<long long>(m.nx), static_cast<long long>(m.ny),
               static_cast<long long>(m.nz), m.a, factor, state.lambda_x, state.lambda_y);
  // sulci run --from asks for this mesh exactly: a as it reads back bit for bit.
  std::fprintf(stderr,
               "%s: run it with: sulci run SCENARIO --from %s --set mesh.nx=%lld --set "
               "mesh.ny=%lld --set mesh.nz=%lld --set mesh.a=%.17g --out DIR\n",
               who, o.out.c_str(), static_cast<long long>(m.nx), static_cast<long long>(m.ny),
               static_cast<long long>(m.nz), m.a);
  return 0;
}

}  // namespace sulci
