#include "app/map_checkpoint.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "reports/output_files.h"
#include "reports/sha256.h"

namespace pushcert::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "pushcert map checkpoint, format 1";
constexpr std::size_t kMaxRunFileBytes = 64 * 1024;  // 512 lines of at most ~30 bytes, with room

std::string hex_double(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", v);
  return buffer;
}

}  // namespace

std::string map_checkpoint_inputs(const std::string& case_fingerprint, const std::string& contact,
                                  const MapOptions& o) {
  std::ostringstream s;
  s << kFormat << "\ncase " << case_fingerprint << "\ncontact " << contact << "\ngrid " << o.grid
    << "\nsamples " << o.samples << "\ntranslations " << o.translations << "\nwindow " << to_string(o.xmin) << " "
    << to_string(o.ymin) << " " << to_string(o.side) << "\nrun " << kMapRun << "\n";
  // The program: a rebuilt pushcert may compute other slacks, so its checkpoints are not
  // reused.
  struct stat st {};
  if (::stat("/proc/self/exe", &st) == 0)
    s << "program " << st.st_size << " " << st.st_mtim.tv_sec << "." << st.st_mtim.tv_nsec << "\n";
  return s.str();
}

MapCheckpoint::MapCheckpoint(const std::string& out_dir, const std::string& what)
    : folder_((fs::path(out_dir) / "map.partial").string()), key_(sha256_hex(what)) {
  const std::string key_file = (fs::path(folder_) / "key").string();
  std::string old;
  if (read_file_whole(key_file, &old, 4096) == ReadFailure::kNone && old == key_ + "\n") {
    // The same map: keep its runs, but not a run file that a stop cut off while it was
    // being written (never read, since only whole files are renamed into place). The
    // map's folder is this run's alone (its lock), so every temporary file here is stale.
    remove_temporary_files(folder_);
    return;
  }
  // Another map's checkpoint, or none: start afresh. The key is written last, so that a
  // stop in between leaves a folder without a key, which is cleared the next time.
  std::error_code ec;
  fs::remove_all(folder_, ec);
  if (ec) throw std::runtime_error("cannot clear the old checkpoint " + folder_ + ": " + ec.message());
  write_file_atomically(key_file, key_ + "\n");
}

std::string MapCheckpoint::run_path(std::size_t run) const {
  char name[32];
  std::snprintf(name, sizeof name, "run-%06zu", run);
  return (fs::path(folder_) / name).string();
}

bool MapCheckpoint::restore(std::size_t run, const std::vector<MapCell*>& cells) const {
  std::string text;
  if (read_file_whole(run_path(run), &text, kMaxRunFileBytes) != ReadFailure::kNone) return false;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != key_) return false;
  if (!std::getline(in, line) || line != "run " + std::to_string(run) + " cells " + std::to_string(cells.size()))
    return false;
  // Parsed into a copy first: the cells are set only if the whole file reads back.
  std::vector<MapCell> read(cells.size());
  for (MapCell& c : read) {
    if (!std::getline(in, line)) return false;
    const std::size_t space = line.find(' ');
    if (space == std::string::npos || line.size() != space + 3) return false;
    const std::string number = line.substr(0, space);
    char* end = nullptr;
    errno = 0;
    c.slack = std::strtod(number.c_str(), &end);
    if (errno != 0 || end != number.c_str() + number.size() || number.empty() || hex_double(c.slack) != number)
      return false;
    const char s = line[space + 1], r = line[space + 2];
    if ((s != 'S' && s != '-') || (r != 'R' && r != '-')) return false;
    c.in_stable = s == 'S';
    c.refuted = r == 'R';
  }
  if (!std::getline(in, line) || line != "end" || std::getline(in, line)) return false;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    cells[k]->slack = read[k].slack;
    cells[k]->in_stable = read[k].in_stable;
    cells[k]->refuted = read[k].refuted;
  }
  return true;
}

void MapCheckpoint::save(std::size_t run, const std::vector<const MapCell*>& cells) const {
  std::string text = key_ + "\nrun " + std::to_string(run) + " cells " + std::to_string(cells.size()) + "\n";
  for (const MapCell* c : cells) {
    text += hex_double(c->slack);
    text += ' ';
    text += c->in_stable ? 'S' : '-';
    text += c->refuted ? 'R' : '-';
    text += '\n';
  }
  text += "end\n";
  write_file_atomically(run_path(run), text);
}

void MapCheckpoint::remove() const {
  std::error_code ec;
  fs::remove_all(folder_, ec);
  if (ec) throw std::runtime_error("cannot remove the checkpoint " + folder_ + ": " + ec.message());
}

}  // namespace pushcert::cli
