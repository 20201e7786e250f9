#pragma once
// What the drawing fuzz targets share: a reader's result on arbitrary bytes is either a
// drawing or a DrawingReadError; a drawing read twice gives the same pieces; a drawing
// of a few pieces is assembled into parts with small tolerances, which either gives
// parts whose outlines are simple counterclockwise polygons or problems with reasons
// (std::invalid_argument from a piece is a refusal too). Anything else is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "geometry/drawing_assembly.h"
#include "geometry/polygon.h"
#include "reports/read_drawing.h"

namespace pushcert::fuzz {

template <class Reader>
int fuzz_drawing(const std::uint8_t* data, std::size_t size, Reader read) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::optional<ReadDrawing> d;
  try {
    d.emplace(read(text, DrawingReadOptions{}));
  } catch (const DrawingReadError&) {
    return 0;
  }
  const ReadDrawing again = read(text, DrawingReadOptions{});
  if (again.contents.pieces.size() != d->contents.pieces.size() || again.problems.size() != d->problems.size())
    __builtin_trap();
  for (std::size_t i = 0; i < d->contents.pieces.size(); ++i)
    if (again.contents.pieces[i].from != d->contents.pieces[i].from || again.contents.pieces[i].to != d->contents.pieces[i].to)
      __builtin_trap();
  // Assembly of small drawings (a big one would only take long), with tolerances that
  // keep the flattened curves to a few hundred vertices.
  if (d->contents.pieces.size() > 32) return 0;
  for (const BoundaryPiece& p : d->contents.pieces)
    for (const Rational* q : {&p.from.x, &p.from.y, &p.center.x, &p.u.x, &p.u.y, &p.v.x, &p.v.y})
      if (std::abs(to_double(*q)) > 1e6 || (sign(*q) != 0 && std::abs(to_double(*q)) < 1e-6)) return 0;
  try {
    const DrawingAssembly a = assemble_parts(d->contents, AssemblyOptions{Rational(1, 1000), Rational(1, 10)});
    for (const DrawnPart& part : a.parts) {
      if (part.disk) continue;
      const PolygonCheck c = check_simple_polygon(part.outline);
      if (c.defect != PolygonDefect::kNone || c.orientation <= 0) __builtin_trap();
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

}  // namespace pushcert::fuzz
