#include "config/UnsupportedFeatures.hpp"

#include "config/XmlDocument.hpp"

#include <array>
#include <string_view>

namespace tether::config {
namespace {

struct Unsupported {
  std::string what; // what the user is told is not supported
  std::string hint;
};

bool startsWith(const std::string& s, std::string_view prefix) {
  return s.rfind(prefix, 0) == 0;
}

/// Element names from the preCICE v3 reference
/// (https://precice.org/configuration-xml-reference.html) that Tether does not implement. Returns
/// false for names it implements or does not know.
bool unsupportedElement(const std::string& name, Unsupported& out) {
  if (startsWith(name, "mapping:")) {
    const std::string method = name.substr(8);
    static constexpr std::array<std::string_view, 4> methods = {
        "nearest-neighbor-gradient", "axial-geometric-multiscale", "radial-geometric-multiscale",
        "coarse-grained"};
    bool known = startsWith(method, "coarse-grained");
    for (std::string_view m : methods)
      known = known || method == m;
    if (!known)
      return false;
    out = {"mapping method '" + method + "' is not supported yet",
           "Tether implements mapping:nearest-neighbor, nearest-projection, "
           "linear-cell-interpolation, rbf-global-direct, "
           "rbf-global-iterative, rbf-pum-direct, rbf, infinite-plate-spline, virtual-surface "
           "and node-to-element"};
    return true;
  }
  if (startsWith(name, "action:")) {
    out = {"data actions (<" + name + ">) are not supported yet",
           "apply the operation in the solver instead"};
    return true;
  }
  if (startsWith(name, "intra-comm:")) {
    out = {"configuring the intra-participant communication (<" + name + ">) is not supported yet",
           "remove the element; Tether picks the communication itself"};
    return true;
  }
  if (name == "watch-integral") {
    out = {"<watch-integral> is not supported yet", "use a <watch-point>"};
    return true;
  }
  if (name == "coupling-scheme:compositional") {
    out = {"<" + name + "> is not supported (it is preCICE v2's)",
           "list the two-participant schemes one after another, as preCICE v3 does"};
    return true;
  }
  if (name == "acceleration:aitken-underrelaxation") {
    out = {"<" + name + "> is not supported yet",
           "use acceleration:IQN-ILS, IQN-IMVJ, aitken or constant"};
    return true;
  }
  return false;
}

/// Attributes of implemented elements that Tether does not implement (none at present: the
/// schema lists what Tether reads; this is where a refused attribute would be named).
bool unsupportedAttribute(const std::string& element, const std::string& attribute,
                          Unsupported& out) {
  (void)element;
  (void)attribute;
  (void)out;
  return false;
}

void walk(xmlNode* node, const std::string& file, Diagnostics& diagnostics) {
  for (xmlNode* child : elementChildren(node)) {
    const std::string name = qualifiedName(child);
    Unsupported unsupported;
    if (unsupportedElement(name, unsupported)) {
      diagnostics.report(
          ConfigError(file, lineOf(child), name, "", unsupported.what, unsupported.hint));
      xmlUnlinkNode(child);
      xmlFreeNode(child);
      continue;
    }
    for (xmlAttr* a = child->properties; a != nullptr;) {
      xmlAttr* next = a->next;
      const std::string attribute = reinterpret_cast<const char*>(a->name);
      if (unsupportedAttribute(name, attribute, unsupported)) {
        diagnostics.report(
            ConfigError(file, lineOf(child), name, attribute, unsupported.what, unsupported.hint));
        xmlRemoveProp(a);
      }
      a = next;
    }
    walk(child, file, diagnostics);
  }
}

} // namespace

void rejectUnsupportedFeatures(xmlNode* root, const std::string& file, Diagnostics& diagnostics) {
  walk(root, file, diagnostics);
}

} // namespace tether::config
