// The sets of a generated model by name (see singc/model_sets.hpp).
#include <singc/model_sets.hpp>

#include <algorithm>

namespace singc {

const SystemModel* find_system(const Model& model, std::string_view name) {
  for (int s = 0; s < model.system_count; ++s) {
    if (name == model.systems[s].name) return &model.systems[s];
  }
  return nullptr;
}

const SystemModel* workspace_alias(const Model& model) {
  if (find_system(model, workspace_set) != nullptr || model.absent_sets != nullptr ||
      model.absent_workspace != nullptr)
    return nullptr;
  return find_system(model, "IO");
}

const SystemModel* default_aspect_boundary(const Model& model) {
  if (model.aspect_boundary == nullptr || find_system(model, "cspace") == nullptr) return nullptr;
  return find_system(model, model.aspect_boundary);
}

const SystemModel* aspect_boundary(const Model& model, std::string_view name) {
  // The cusp points are a few points of the inverse set: they part no region from another.
  if (name == "cspace" || name == workspace_set || name == cusp_set) return nullptr;
  return find_system(model, name);
}

std::vector<std::string> aspect_boundary_names(const Model& model) {
  std::vector<std::string> names;
  for (int s = 0; s < model.system_count; ++s)
    if (aspect_boundary(model, model.systems[s].name) != nullptr)
      names.push_back(model.systems[s].name);
  return names;
}

std::optional<std::array<const SystemModel*, singularity_types.size()>> singularity_models(
    const Model& model) {
  std::array<const SystemModel*, singularity_types.size()> systems{};
  for (std::size_t t = 0; t < singularity_types.size(); ++t) {
    systems[t] = find_system(model, singularity_types[t]);
    if (systems[t] == nullptr) return std::nullopt;
  }
  return systems;
}

std::vector<std::string> set_names(const Model& model) {
  std::vector<std::string> names;
  for (int s = 0; s < model.system_count; ++s) names.push_back(model.systems[s].name);
  if (workspace_alias(model) != nullptr) names.push_back(workspace_set);
  if (singularity_models(model)) names.push_back(all_set);
  if (default_aspect_boundary(model) != nullptr) names.push_back(aspects_set);
  return names;
}

std::string missing_set_message(const Model& model, std::string_view name) {
  std::string sets;
  for (const std::string& set : set_names(model)) sets += (sets.empty() ? "" : ", ") + set;
  const std::string set(name);
  const bool built_in = name == all_set || name == workspace_set || name == aspects_set ||
                        std::find(singularity_types.begin(), singularity_types.end(), name) !=
                            singularity_types.end();
  if (built_in && model.absent_sets != nullptr)
    return "no set '" + set + "' for " + model.name + ": " + model.absent_sets + " (sets: " + sets +
           ")";
  if (name == workspace_set && model.absent_workspace != nullptr)
    return "no set 'workspace' for " + std::string(model.name) + ": " + model.absent_workspace +
           " (sets: " + sets + ")";
  if (name == cusp_set)
    return "no set 'cusp' for " + std::string(model.name) +
           ": it is built for 3R positioning arms written as links and joints (three revolute "
           "joints' rates as the inputs, velocity(LINK.P) as the output, no passive joints, "
           "without singc --frames variables) (sets: " +
           sets + ")";
  if (name == aspects_set)
    return "no set 'aspects' for " + std::string(model.name) +
           ": it needs a configuration space and a velocity equation (sets: " + sets + ")";
  return "unknown set '" + set + "' (sets: " + sets + ")";
}

}  // namespace singc
