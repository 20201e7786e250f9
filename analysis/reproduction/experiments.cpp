#include "analysis/reproduction/experiments.h"

#include "analysis/reproduction/items.h"

namespace pushcert::reproduction {

const std::vector<Experiment>& experiments() {
  static const std::vector<Experiment> all = [] {
    std::vector<Experiment> v;
    for (auto group : {control_system_experiments, point_contact_experiments, line_contact_mechanics_experiments,
                       stable_controllability_experiments, planning_experiments, finding_experiments,
                       physics_experiments})
      for (Experiment& e : group()) v.push_back(std::move(e));
    return v;
  }();
  return all;
}

const Experiment* find_experiment(const std::string& id) {
  for (const Experiment& e : experiments())
    if (e.id == id) return &e;
  return nullptr;
}

}  // namespace pushcert::reproduction
