#include "analysis/reproduction/reproduction.h"

#include <chrono>
#include <exception>
#include <stdexcept>

namespace pushcert::reproduction {

const char* to_string(Status s) {
  switch (s) {
    case Status::kReproduced: return "reproduced";
    case Status::kFailed: return "failed";
    case Status::kNotRun: return "not_run";
  }
  return "not_run";
}

const Case& Inputs::find_case(const std::string& name) const {
  for (const NamedCase& c : cases)
    if (c.name == name) return c.value;
  throw std::invalid_argument("the bundled case '" + name + "' is missing from the inputs");
}

const Scene& Inputs::find_scene(const std::string& name) const {
  for (const NamedScene& s : scenes)
    if (s.name == name) return s.value;
  throw std::invalid_argument("the bundled scene '" + name + "' is missing from the inputs");
}

ItemResult not_run(const Experiment& e) {
  ItemResult r;
  r.id = e.id;
  r.claim = e.claim;
  r.section = e.section;
  r.status = Status::kNotRun;
  return r;
}

ItemResult run_item(const Experiment& e, const Inputs& in) {
  ItemResult r = not_run(e);
  const auto start = std::chrono::steady_clock::now();
  try {
    e.run(in, r);
  } catch (const std::exception& x) {
    r.status = Status::kFailed;
    r.detail = std::string("the experiment stopped: ") + x.what();
    if (r.result.empty()) r.result = r.detail;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  in.report(1);
  return r;
}

}  // namespace pushcert::reproduction
