#include "app/progress_bar.h"

namespace pushcert::cli {

void draw_progress_bar(std::ostream& err, const std::string& before, std::size_t done, std::size_t total,
                       const std::string& after) {
  constexpr std::size_t kWidth = 30;
  const std::size_t filled = total ? kWidth * done / total : kWidth;
  err << "\r" << before << "[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << done << "/"
      << total << " " << after << std::flush;
  if (done == total) err << "\n";
}

}  // namespace pushcert::cli
