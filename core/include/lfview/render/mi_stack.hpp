#pragma once
// The micro-image stack (docs/hexagonal-and-rotated-grids.md section 2):
// every MI of a hexagonal or rotated grid read in the lattice frame (turned
// MIs bilinearly, rounded to the image's sample type once) and laid side by
// side as `w x h` blocks, an ordinary lenslet image with an integer pitch and
// origin 0. A grid with staggered columns is stacked transposed, so that the
// hexagonal renderers see staggered rows only.
#include <memory>

#include "lfview/render/geometry.hpp"

namespace lf {

// Whether the stack of `grid` is transposed (hexagonal, columns staggered).
bool stack_transposed(const LensletGrid& grid);

// The stack of a light field whose grid is not rectilinear: its grid is the
// stack's (pitch w x h, origin 0; rows and columns exchanged when
// transposed), its flip the light field's.
LightField build_mi_stack(const LightField& lf);

// The light field's stack: lf.stack when it was attached, else built now.
std::shared_ptr<const LightField> mi_stack(const LightField& lf);

// Attaches the stack when the grid needs one (opening a file, generating a
// synthetic one): every rendering then reads it without building it again.
void attach_mi_stack(LightField& lf);

}  // namespace lf
