#include "reports/drawing_reader.h"

#include <filesystem>

#include "reports/dxf_reader.h"
#include "reports/outline_reader.h"
#include "reports/svg_reader.h"

namespace pushcert {

std::optional<DrawingFormat> drawing_format(const std::string& file_name, const std::string& text) {
  if (text.compare(0, 18, "AutoCAD Binary DXF") == 0) return DrawingFormat::kDxf;
  std::size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r' || text[i] == '\n')) ++i;
  if (i < text.size() && text[i] == '<') return DrawingFormat::kSvg;
  if (i < text.size() && text[i] == '0') {
    const std::size_t nl = text.find('\n', i);
    if (nl != std::string::npos && text.compare(nl + 1, 7, "SECTION") == 0) return DrawingFormat::kDxf;
  }
  const std::string ext = ascii_lower(std::filesystem::path(file_name).extension().string());
  if (ext == ".dxf") return DrawingFormat::kDxf;
  if (ext == ".svg") return DrawingFormat::kSvg;
  if (ext == ".csv" || ext == ".txt" || ext == ".xy") return DrawingFormat::kOutline;
  return std::nullopt;
}

ReadDrawing read_drawing(DrawingFormat format, const std::string& text, const DrawingReadOptions& options) {
  switch (format) {
    case DrawingFormat::kDxf: return read_dxf(text, options);
    case DrawingFormat::kSvg: return read_svg(text, options);
    case DrawingFormat::kOutline: return read_outline_points(text, options);
  }
  return {};
}

}  // namespace pushcert
