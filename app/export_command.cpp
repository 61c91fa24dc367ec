#include "app/export_command.h"

#include <cstdio>

#include "common/atomic_file.h"
#include "sim/io/checkpoint.h"
#include "sim/io/vtu_export.h"

namespace sulci {

int export_command(const std::string& checkpoint, const std::string& vtu_path, VtuFormat format) {
  try {
    // Not over the checkpoint itself, nor any other file that is not a VTU.
    check_replaceable(vtu_path, kVtuSignature, "a VTK file");
    const Checkpoint c = load_checkpoint(checkpoint);
    Simulation sim(c.scenario);
    sim.restore(c.state);
    sim.evaluate_forces();  // fills the self-contact flags
    write_vtu(vtu_path, sim, format);
    std::fprintf(stderr, "sulci export: wrote %s (%zu tetrahedra, %s)\n", vtu_path.c_str(),
                 sim.mesh().tets.size(),
                 format == VtuFormat::kAscii           ? "ASCII"
                 : format == VtuFormat::kBinaryFloat32 ? "binary, zlib-compressed, Float32"
                                                       : "binary, zlib-compressed");
    return 0;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "sulci export: %s\n", e.what());
    return 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sulci export: %s\n", e.what());
    return 2;
  }
}

}  // namespace sulci
