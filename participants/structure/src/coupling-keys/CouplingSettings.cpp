#include "coupling-keys/CouplingSettings.hpp"

namespace tether::structure {

void addCouplingKeys(std::map<std::string, std::string>& keys, CouplingKeyOptions options) {
  const CouplingSettings defaults;
  keys.insert({{"coupling.config", "-"},
               {"coupling.participant", defaults.participant},
               {"coupling.mesh", defaults.mesh},
               {"coupling.displacement", defaults.displacement},
               {"coupling.rotation", defaults.rotation},
               {"coupling.force", defaults.force},
               {"coupling.moment", defaults.moment}});
  if (options.span)
    keys.insert({"coupling.span", "1"});
}

CouplingSettings readCouplingKeys(const participant::InputFile& in, CouplingKeyOptions options) {
  CouplingSettings s;
  const std::string config = in.text("coupling.config");
  if (config != "-" && config != "none")
    s.configuration = in.path("coupling.config");
  s.participant = in.text("coupling.participant");
  s.mesh = in.text("coupling.mesh");
  s.displacement = in.text("coupling.displacement");
  s.force = in.text("coupling.force");
  for (auto [key, name] :
       {std::pair{"coupling.rotation", &s.rotation}, std::pair{"coupling.moment", &s.moment}}) {
    *name = in.text(key);
    if (*name == "none") {
      if (!options.rotationMayBeNone)
        in.fail(key, "cannot be none for this participant (it exchanges rotations and moments)");
      name->clear();
    }
  }
  if (options.span) {
    s.span = in.number("coupling.span");
    if (!(s.span > 0))
      in.fail("coupling.span", "must be positive, not " + in.text("coupling.span"));
  }
  return s;
}

} // namespace tether::structure
