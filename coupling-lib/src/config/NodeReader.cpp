#include "config/NodeReader.hpp"

#include "config/XmlDocument.hpp"

#include <stdexcept>

namespace tether::config {

SourceLocation NodeReader::where(const xmlNode* node) const {
  return {file_, lineOf(node)};
}

std::string NodeReader::text(const xmlNode* node, const char* attribute,
                             const std::string& fallback) const {
  return attributeOf(node, attribute).value_or(fallback);
}

bool NodeReader::boolean(const xmlNode* node, const char* attribute, bool fallback) const {
  const auto value = attributeOf(node, attribute);
  if (!value)
    return fallback;
  // t:boolean (types.xsd), preCICE's reading: true/yes/on/1 or false/no/off/0, whitespace
  // collapsed by the schema.
  const std::string& v = *value;
  const auto begin = v.find_first_not_of(" \t\r\n"), end = v.find_last_not_of(" \t\r\n");
  const std::string word = begin == std::string::npos ? "" : v.substr(begin, end - begin + 1);
  return word == "true" || word == "yes" || word == "on" || word == "1";
}

double NodeReader::number(const xmlNode* node, const char* attribute, double fallback) const {
  const auto value = attributeOf(node, attribute);
  if (!value)
    return fallback;
  try {
    return std::stod(*value);
  } catch (const std::exception&) {
    return fallback; // unreachable after schema validation
  }
}

int NodeReader::integer(const xmlNode* node, const char* attribute, int fallback) const {
  const auto value = attributeOf(node, attribute);
  if (!value)
    return fallback;
  try {
    return std::stoi(*value);
  } catch (const std::exception&) {
    return fallback; // unreachable after schema validation
  }
}

void NodeReader::notSupported(const xmlNode* node, const std::string& attribute,
                              const std::string& what, const std::string& hint) {
  diagnostics_.report(where(node), qualifiedName(node), attribute, what + " is not supported yet",
                      hint);
}

bool AtMostOnce::first(const xmlNode* node, NodeReader& reader) {
  const std::string name = qualifiedName(node);
  const auto [it, inserted] = firstLine_.emplace(name, lineOf(node));
  if (!inserted) {
    const std::string parent = node->parent != nullptr ? qualifiedName(node->parent) : "";
    reader.diagnostics().report(reader.where(node), name, "",
                                "may appear only once in <" + parent + ">",
                                "the first one is on line " + std::to_string(it->second));
  }
  return inserted;
}

} // namespace tether::config
