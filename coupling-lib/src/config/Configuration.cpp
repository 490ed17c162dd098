// The reading pipeline: well-formed XML -> unsupported preCICE features -> XSD -> structs ->
// semantic checks. Each stage only runs on input the previous stages accepted.
#include "config/Configuration.hpp"

#include "config/ConfigurationParser.hpp"
#include "config/Diagnostics.hpp"
#include "config/SchemaValidator.hpp"
#include "config/SemanticChecks.hpp"
#include "config/Suggestions.hpp"
#include "config/UnsupportedFeatures.hpp"
#include "config/XmlDocument.hpp"

#include <algorithm>

namespace tether::config {

const DataConfig* Configuration::findData(const std::string& name) const {
  const auto it =
      std::find_if(data.begin(), data.end(), [&](const DataConfig& d) { return d.name == name; });
  return it != data.end() ? &*it : nullptr;
}

const MeshConfig* Configuration::findMesh(const std::string& name) const {
  const auto it = std::find_if(meshes.begin(), meshes.end(),
                               [&](const MeshConfig& m) { return m.name == name; });
  return it != meshes.end() ? &*it : nullptr;
}

const ParticipantConfig* Configuration::findParticipant(const std::string& name) const {
  const auto it = std::find_if(participants.begin(), participants.end(),
                               [&](const ParticipantConfig& p) { return p.name == name; });
  return it != participants.end() ? &*it : nullptr;
}

bool CouplingSchemeConfig::involves(const std::string& p) const {
  const auto all = members();
  return std::find(all.begin(), all.end(), p) != all.end();
}

std::vector<std::pair<std::string, std::string>> CouplingSchemeConfig::pairs() const {
  if (!isMulti())
    return {{first, second}};
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& p : participants)
    if (p != controller)
      out.emplace_back(p, controller);
  return out;
}

std::vector<const CouplingSchemeConfig*>
Configuration::findCouplingSchemesOf(const std::string& participant) const {
  std::vector<const CouplingSchemeConfig*> schemes;
  for (const CouplingSchemeConfig& s : couplingSchemes)
    if (s.involves(participant))
      schemes.push_back(&s);
  return schemes;
}

const M2NConfig* Configuration::findM2N(const std::string& a, const std::string& b) const {
  const auto it = std::find_if(m2ns.begin(), m2ns.end(), [&](const M2NConfig& m) {
    return (m.acceptor == a && m.connector == b) || (m.acceptor == b && m.connector == a);
  });
  return it != m2ns.end() ? &*it : nullptr;
}

namespace {

Configuration read(const std::string& path, Diagnostics& diagnostics) {
  XmlDocPtr doc = loadConfigurationDocument(path);
  xmlNode* root = xmlDocGetRootElement(doc.get());
  rejectUnsupportedFeatures(root, path, diagnostics);
  // Later stages assume a schema-valid tree (required attributes present, numbers parse).
  if (!validateAgainstSchema(doc.get(), path, diagnostics))
    return {};
  Configuration config = buildConfiguration(root, path, diagnostics);
  checkSemantics(config, diagnostics);
  for (std::string& w : diagnostics.takeWarnings())
    config.warnings.push_back(std::move(w));
  return config;
}

} // namespace

Configuration parseConfiguration(const std::string& path) {
  Diagnostics diagnostics(false);
  return read(path, diagnostics);
}

std::vector<ConfigError> validateConfiguration(const std::string& path,
                                               const std::string& participant) {
  Diagnostics diagnostics(true);
  Configuration config;
  try {
    config = read(path, diagnostics);
  } catch (const ConfigError& error) {
    // Unreadable or not well-formed: nothing else can be checked.
    std::vector<ConfigError> errors = diagnostics.take();
    errors.push_back(error);
    return errors;
  }
  if (!participant.empty() && !diagnostics.hasErrors() &&
      config.findParticipant(participant) == nullptr) {
    std::vector<std::string> names;
    for (const ParticipantConfig& p : config.participants)
      names.push_back(p.name);
    diagnostics.report(ConfigError(
        path, 0, "", "", "participant '" + participant + "' is not defined in this configuration",
        suggestName(participant, names)));
  }
  return diagnostics.take();
}

} // namespace tether::config
