#pragma once
// Shared by the analysis sources: which votes belong to a unit and the
// condition index of an image in it.
#include "lfview/analysis/analysis.hpp"

namespace lf::analysis {

bool in_unit(const Dataset& d, const Unit& u, int pair);
// Index of the stimulus's condition in the unit (its algorithm, or the image
// itself), -1 when it is not one of them.
int condition_of(const Dataset& d, const Unit& u, int stimulus);
// Scheffe (Ura) for one unit: subjects are the participants with a complete
// design, or in algorithm comparisons of two algorithms participant x pair.
ScheffeUnit scheffe_for(const Dataset& d, const Unit& u, int unit_index);

}  // namespace lf::analysis
