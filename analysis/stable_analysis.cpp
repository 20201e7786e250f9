#include "analysis/stable_analysis.h"

#include <stdexcept>

#include "geometry/wrench_pieces.h"

namespace pushcert {

namespace {

ContactStable analyze_contact(const Case& c, const ContactSpec& spec) {
    ContactStable result;
    switch (spec.type) {
      case ContactSpec::Type::kLine:
        result.region = stable(c.slider, spec.line, c.mu);
        result.composite = result.region->composite;
        break;
      case ContactSpec::Type::kPoint:
        result.composite = composite_friction_cone(spec.point, c.mu);
        break;
      case ContactSpec::Type::kPointEdge: {
        const std::vector<Vec2>& v = c.slider.vertices();
        const std::size_t k = static_cast<std::size_t>(spec.edge);
        result.composite = segment_piece(v[k], v[(k + 1) % v.size()], c.slider.edge_inward_normal(spec.edge), c.mu).cone;
        break;
      }
      case ContactSpec::Type::kBoundary:
        // A disk: the diameter through the COF is a pure normal force, and no single
        // point's (planar) cone has an interior.
        if (c.slider.circle()) {
          result.pure_force = PureForce::kBoundary;
          break;
        }
        // The best class over the edges and vertices (a union, not one cone).
        for (const WrenchPiece& piece : boundary_pieces(c.slider, c.mu)) {
          const PureForce p = piece.cone.pure_force;
          if (p == PureForce::kInterior || (p == PureForce::kBoundary && result.pure_force == PureForce::kNone))
            result.pure_force = p;
        }
        break;
    }
    if (result.composite) result.pure_force = result.composite->pure_force;
    return result;
}

}  // namespace

std::vector<ContactStable> analyze_stable(const Case& c) {
  std::vector<ContactStable> out;
  out.reserve(c.contacts.size());
  for (const ContactSpec& spec : c.contacts) out.push_back(analyze_contact(c, spec));
  return out;
}

std::vector<ContactStable> analyze_stable(const Case& c, const std::vector<std::size_t>& only) {
  std::vector<ContactStable> out(c.contacts.size());
  for (std::size_t i : only) {
    if (i >= c.contacts.size()) throw std::invalid_argument("analyze_stable: contact index out of range");
    out[i] = analyze_contact(c, c.contacts[i]);
  }
  return out;
}

}  // namespace pushcert
