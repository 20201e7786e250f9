#pragma once
// A drawing's pieces assembled into parts: loops chained, outer loops and holes told
// apart, curves flattened outward, line contacts chosen. No files: readers in reports/
// fill the DrawingContents.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geometry/boundary_piece.h"
#include "geometry/exact.h"
#include "geometry/loop_chaining.h"
#include "geometry/slider.h"

namespace pushcert {

/// A segment the designer drew on the contact layer (drawing frame).
struct DrawnContactSegment {
  Vec2 from, to;
  std::string source;      ///< the entity, for messages
  std::string default_id;  ///< the id when no label touches it (e.g. the DXF handle)
};

/// A point of the drawing: a center-of-friction mark, or where a label sits.
struct DrawnPoint {
  Vec2 at;
  std::string source;
};

/// A point pusher the designer drew on the point-contact layer (drawing frame): a point
/// on a part's boundary, or a whole outline edge (a point pusher anywhere on it).
struct DrawnPointContact {
  Vec2 at;
  std::optional<Vec2> edge_to;  ///< set: the segment from `at` to it, an outline edge
  std::string source;
  std::string default_id;
};

/// A text of the drawing at a point: a contact's id when it touches a contact segment,
/// else a part's name when it lies inside the part.
struct DrawnLabel {
  Vec2 at;
  std::string text;
};

/// What a reader found in a drawing, in the drawing's frame and output units.
struct DrawingContents {
  std::vector<BoundaryPiece> pieces;  ///< the outlines' pieces
  std::vector<DrawnContactSegment> contact_segments;
  std::vector<DrawnPointContact> point_contacts;
  /// Segments on the point-normal layer: from a point contact along its pusher's normal
  /// (into the part), for a point contact at a vertex.
  std::vector<DrawnContactSegment> point_normals;
  std::vector<DrawnPoint> cof_points;
  std::vector<DrawnLabel> labels;
  /// Names of whole pieces' groups: piece index -> a name from the drawing (an SVG
  /// element id, a DXF block name); empty where none.
  std::vector<std::string> piece_names;
};

/// Tolerances of the assembly, in the drawing's units (both positive).
struct AssemblyOptions {
  Rational tolerance;        ///< largest gap closed between piece ends
  Rational chord_tolerance;  ///< largest deviation of a flattened curve
};

/// A line contact of a part: on a hull edge of its outline.
struct PartContact {
  std::string id;
  Vec2 from, to;
  std::optional<std::size_t> edge;  ///< the outline edge, when it is exactly one
};

/// A point contact of a part (Section 3.2): at a point of its outline (with the
/// pusher's normal when drawn; needed at a vertex), or anywhere on outline edge `edge`.
struct PartPointContact {
  std::string id;
  Vec2 at;
  std::optional<Vec2> normal;
  std::optional<std::size_t> edge;  ///< set: a point pusher anywhere on this outline edge
};

/// One part: an outer loop and the holes inside it.
struct DrawnPart {
  std::vector<Vec2> outline;              ///< counterclockwise, contains the drawn part
  std::vector<std::vector<Vec2>> holes;   ///< each inside the drawn hole, counterclockwise
  std::optional<Circle> disk;             ///< a part bounded by one full circle, no holes
  std::vector<PartContact> contacts;      ///< line contacts (none for a disk)
  std::vector<PartPointContact> point_contacts;  ///< from the point-contact layer
  bool designer_contacts = false;         ///< the contacts come from the contact layer
  std::optional<Vec2> cof_mark;           ///< a center-of-friction point inside it
  Vec2 centroid;                          ///< area centroid of outline minus holes, exact
  std::string name;                       ///< from a label inside it or the pieces; may be empty
  std::string source;                     ///< its first piece, for messages
  std::size_t curves = 0;                 ///< curved pieces flattened
  std::size_t pieces = 0;                 ///< pieces of its loops
};

/// Something in the drawing that cannot become (part of) a case.
struct DrawingProblem {
  std::string source;  ///< the entity
  std::string reason;
};

/// What assemble_parts returns: the good parts in a deterministic order (by the
/// lexicographically smallest outline vertex), the gaps closed, and the problems
/// (every part a problem touches is left out).
struct DrawingAssembly {
  std::vector<DrawnPart> parts;
  std::vector<ClosedGap> gaps;
  std::vector<DrawingProblem> problems;
};

/// Assembles the parts of a drawing:
/// 1. pieces chained into loops (chain_loops with options.tolerance);
/// 2. each loop flattened (outward_chain) and checked simple; loops nested by exact
///    point location: a loop inside an even number of others is an outer loop (a part),
///    inside an odd number a hole of the innermost; loops that cross or touch are a
///    problem ("overlapping");
/// 3. curves re-flattened to the side away from the material (outer loops grow, holes
///    shrink), so the outline contains the drawn part and every hole polygon lies in its
///    drawn hole; the support region outline minus holes then contains the footprint;
/// 4. contacts: the contact-layer segments that lie on a hull edge of a part (each must
///    lie on one; a label within the chord tolerance gives its id) replace that part's
///    hull contacts; otherwise hull_line_contacts of the outline, ids "h1", "h2", ...;
/// 5. point contacts: each drawn point must lie on a part's outline (exactly; a
///    segment must be one of its edges), its id from a label within the chord
///    tolerance, its normal from a point-normal segment starting exactly at it;
/// 6. a center-of-friction point strictly inside a part (not in a hole) is its
///    cof_mark; a label inside a part names it.
/// Exact throughout. O(m log m) for m pieces plus the flattened vertices, and
/// O(n_a n_b) for each pair of loops whose bounding boxes overlap.
DrawingAssembly assemble_parts(const DrawingContents& contents, const AssemblyOptions& options);

}  // namespace pushcert
