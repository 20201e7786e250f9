#pragma once
// The class of a line contact by what it does alone: the colour it gets in the part
// report's overview and the layer it lies on in a DXF export.

#include <cstddef>
#include <vector>

#include "analysis/controllability/controllability.h"
#include "analysis/stable_analysis.h"

namespace pushcert {

/// What one line contact does alone, the colour it gets in the overview.
enum class ContactAlone {
  kStlc,          ///< STLC pushed on this contact alone
  kControllable,  ///< controllable alone, not STLC
  kStable,        ///< Stable finds directions, but the contact alone is not controllable
  kNoDirection,   ///< Stable finds no direction for it
  kNotCertified,  ///< no verdict of the contact alone was given
};

/// The class of line contact `contact` alone, from the verdicts `sets` (the set {contact}
/// among them, if present) and its Stable region.
ContactAlone contact_alone(const std::vector<ContactStable>& stable, const std::vector<SetVerdicts>& sets,
                           std::size_t contact);

}  // namespace pushcert
