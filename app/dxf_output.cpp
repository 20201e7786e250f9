#include "app/dxf_output.h"

#include <filesystem>
#include <regex>

#include <unistd.h>
#include <stdexcept>

#include "analysis/controllability/controllability.h"
#include "app/commands.h"
#include "reports/contact_alone.h"
#include "reports/output_files.h"

namespace pushcert::cli {

DxfExportContent dxf_content(const Case& c, const std::vector<ContactStable>& stable) {
  DxfExportContent content;
  content.stable = stable;
  content.alone.assign(c.contacts.size(), ContactAlone::kNotCertified);
  std::vector<SetVerdicts> alone;
  for (std::size_t k = 0; k < c.contacts.size(); ++k)
    if (c.contacts[k].type == ContactSpec::Type::kLine) alone.push_back(certify_set(c, stable, {k}));
  for (std::size_t k = 0; k < c.contacts.size(); ++k)
    if (c.contacts[k].type == ContactSpec::Type::kLine) content.alone[k] = contact_alone(stable, alone, k);
  // pushcert import writes "imported from F (SOURCE, in mm)" into the comment.
  static const std::regex kUnits(R"(^imported from .*, in ([a-z]+)\))");
  std::smatch m;
  if (std::regex_search(c.comment, m, kUnits)) content.units = m[1].str();
  return content;
}

std::string dxf_path_problem(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return "--dxf needs a file name";
  std::error_code ec;
  if (fs::is_directory(path, ec)) return path + " is a folder";
  // The nearest existing ancestor must be a folder we may write in (the rest is created).
  fs::path dir = fs::absolute(fs::path(path), ec).parent_path();
  while (!dir.empty() && !fs::exists(dir, ec) && dir != dir.parent_path()) dir = dir.parent_path();
  if (!fs::is_directory(dir, ec)) return dir.string() + " is not a folder";
  if (access(dir.c_str(), W_OK) != 0) return "cannot write in " + dir.string();
  return "";
}

int write_dxf(const Case& c, const DxfExportContent& content, const std::string& path, const std::string& command,
              std::ostream& err, DxfExport* result) {
  const DxfExport dxf = dxf_export(c, content);
  try {
    write_file_atomically(path, dxf.text);
  } catch (const std::runtime_error& e) {
    err << "pushcert " << command << ": error: cannot write the DXF: " << e.what() << "\n";
    return kExitFailure;
  }
  if (dxf.rounded > 0)
    err << "pushcert " << command << ": note: " << path << ": " << dxf.rounded << " of " << dxf.coordinates
        << " coordinates are not decimal and were rounded to 17 significant digits (the round trip through "
           "import is exact for decimal coordinates only)\n";
  if (result) *result = dxf;
  return kExitOk;
}

}  // namespace pushcert::cli
