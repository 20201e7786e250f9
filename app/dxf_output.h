#pragma once
// `--dxf OUT.dxf` of certify and design: the DXF export (reports/dxf_export.h) of a
// case and its results, written atomically, with what was rounded said on stderr.

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "analysis/case.h"
#include "analysis/stable_analysis.h"
#include "reports/dxf_export.h"

namespace pushcert::cli {

/// The class of every line contact alone (certify_set of {k} over `stable`, then
/// contact_alone), and the drawing's units from the case's comment when import wrote
/// it ("" otherwise): the parts of an export that certify and design fill alike.
DxfExportContent dxf_content(const Case& c, const std::vector<ContactStable>& stable);

/// Why `path` cannot take the DXF, checked before anything is computed (bad input):
/// empty, a folder, or under a path that is no folder or cannot be written in. Empty
/// when it can.
std::string dxf_path_problem(const std::string& path);

/// Writes the export to `path` atomically (nothing half-written; a missing folder is
/// created). Returns kExitOk, or kExitFailure after printing the reason (an unwritable
/// path). Prints "N of M coordinates are not decimal and were rounded" on `err` when
/// some were; `*result` (if not null) gets the export's counts.
int write_dxf(const Case& c, const DxfExportContent& content, const std::string& path, const std::string& command,
              std::ostream& err, DxfExport* result = nullptr);

}  // namespace pushcert::cli
