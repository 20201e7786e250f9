#include "reports/contact_alone.h"

namespace pushcert {

ContactAlone contact_alone(const std::vector<ContactStable>& stable, const std::vector<SetVerdicts>& sets,
                           std::size_t contact) {
  if (contact < stable.size() && stable[contact].region && stable[contact].region->empty())
    return ContactAlone::kNoDirection;
  for (const SetVerdicts& v : sets)
    if (v.contacts.size() == 1 && v.contacts[0] == contact)
      return v.stlc ? ContactAlone::kStlc : v.controllable ? ContactAlone::kControllable : ContactAlone::kStable;
  return ContactAlone::kNotCertified;
}

}  // namespace pushcert
