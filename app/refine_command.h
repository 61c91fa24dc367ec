#pragma once
/// @file refine_command.h
/// `sulci refine STATE.ckpt --out NEW.ckpt [--factor 2]`: a saved state
/// carried onto the lattice with `factor` times the nodes along x, y and z in
/// the same box, for a finer run (sulci run SCENARIO --from NEW.ckpt).

#include <string>

namespace sulci {

struct RefineOptions {
  std::string checkpoint;    ///< the state to refine
  std::string out;           ///< the refined checkpoint to write
  std::string factor = "2";  ///< as given: checked here, so its error names the range
  bool force = false;        ///< replace an existing checkpoint at `out` (never the input)
};

/// Returns 0 written; 2 bad input (a factor outside 2 to 4, an unreadable
/// checkpoint, a refined mesh too large, a refined state with inverted
/// elements or a surface through itself, `out` naming the input or an
/// existing checkpoint without --force); 4 `out` cannot be written (or is
/// a file of another kind).
int refine_command(const RefineOptions& options);

}  // namespace sulci
