// Parsing of <coupling-scheme:...> and its <acceleration:...> into CouplingSchemeConfig.
#include "config/NodeReader.hpp"
#include "config/XmlDocument.hpp"

namespace tether::config {
namespace {

SchemeType schemeType(const std::string& name) {
  if (name == "coupling-scheme:parallel-explicit")
    return SchemeType::ParallelExplicit;
  if (name == "coupling-scheme:serial-implicit")
    return SchemeType::SerialImplicit;
  if (name == "coupling-scheme:parallel-implicit")
    return SchemeType::ParallelImplicit;
  if (name == "coupling-scheme:multi")
    return SchemeType::Multi;
  return SchemeType::SerialExplicit;
}

ConvergenceMeasureConfig parseMeasure(const xmlNode* node, const std::string& name, NodeReader& r) {
  ConvergenceMeasureConfig m;
  m.type = name == "absolute-convergence-measure"               ? MeasureType::Absolute
           : name == "residual-relative-convergence-measure"    ? MeasureType::ResidualRelative
           : name == "absolute-or-relative-convergence-measure" ? MeasureType::AbsoluteOrRelative
                                                                : MeasureType::Relative;
  m.data = r.text(node, "data");
  m.mesh = r.text(node, "mesh");
  m.limit = r.number(node, "limit", 0.0);
  m.absLimit = r.number(node, "abs-limit", 0.0);
  m.relLimit = r.number(node, "rel-limit", 0.0);
  m.strict = r.boolean(node, "strict", false);
  m.suffices = r.boolean(node, "suffices", false);
  m.where = r.where(node);
  return m;
}

void parseFilter(const xmlNode* node, AccelerationConfig& a, NodeReader& r) {
  const std::string type = r.text(node, "type", "QR3");
  a.filter = type == "QR1"            ? FilterType::QR1
             : type == "QR1-absolute" ? FilterType::QR1Absolute
             : type == "QR3"          ? FilterType::QR3
                                      : FilterType::QR2;   // the schema allows only these four
  a.filterLimit = r.number(node, "limit", 1e-16); // preCICE's defaults of <filter>
}

void parsePreconditioner(const xmlNode* node, AccelerationConfig& a, NodeReader& r) {
  const std::string type = r.text(node, "type", "residual-sum");
  a.preconditioner = type == "constant"   ? PreconditionerType::Constant
                     : type == "value"    ? PreconditionerType::Value
                     : type == "residual" ? PreconditionerType::Residual
                                          : PreconditionerType::ResidualSum;
  a.preconditionerFreezeAfter = r.integer(node, "freeze-after", -1);
  a.preconditionerUpdateOnThreshold = r.boolean(node, "update-on-threshold", true);
}

AccelerationConfig parseAcceleration(const xmlNode* node, NodeReader& r) {
  AccelerationConfig a;
  const std::string name = qualifiedName(node);
  a.type = name == "acceleration:constant"   ? AccelerationType::Constant
           : name == "acceleration:aitken"   ? AccelerationType::Aitken
           : name == "acceleration:IQN-IMVJ" ? AccelerationType::IQNIMVJ
                                             : AccelerationType::IQNILS;
  const bool quasiNewton =
      a.type == AccelerationType::IQNILS || a.type == AccelerationType::IQNIMVJ;
  if (quasiNewton && !r.boolean(node, "reduced-time-grid", true))
    r.notSupported(node, "reduced-time-grid", "reduced-time-grid=\"false\"",
                   "the quasi-Newton system is built from the window ends; leave it out");
  // always-build-jacobian assembles J instead of its action: the same iterates.
  const bool buildsJacobian =
      a.type == AccelerationType::IQNIMVJ && r.boolean(node, "always-build-jacobian", false);
  bool restartGiven = false;
  a.where = r.where(node);
  bool hasRelaxation = false, hasFilter = false, maxUsedGiven = false, reusedGiven = false;
  AtMostOnce once;
  for (const xmlNode* child : elementChildren(node)) {
    const std::string childName = qualifiedName(child);
    if (childName != "data" && !once.first(child, r))
      continue;
    if (childName == "relaxation" || childName == "initial-relaxation") {
      a.relaxation = r.number(child, "value", a.relaxation);
      a.enforceInitialRelaxation = r.boolean(child, "enforce", false);
      hasRelaxation = true;
      // A factor above 1 over-relaxes and typically diverges; preCICE demands (0, 1].
      if (!(a.relaxation > 0.0 && a.relaxation <= 1.0))
        r.diagnostics().report(r.where(child), childName, "value",
                               "relaxation factor " + r.text(child, "value") +
                                   " is outside the range (0, 1]",
                               "typical values are 0.1 to 0.5");
    } else if (childName == "max-used-iterations") {
      a.maxUsedIterations = r.integer(child, "value", a.maxUsedIterations);
      maxUsedGiven = true;
      if (a.maxUsedIterations < 1)
        r.diagnostics().report(r.where(child), childName, "value", "must be at least 1",
                               "the quasi-Newton system needs at least one column");
    } else if (childName == "time-windows-reused") {
      a.timeWindowsReused = r.integer(child, "value", a.timeWindowsReused);
      reusedGiven = true;
      if (a.timeWindowsReused < 0)
        r.diagnostics().report(r.where(child), childName, "value", "must be 0 or more");
    } else if (childName == "data") {
      a.data.push_back({r.text(child, "name"), r.text(child, "mesh"),
                        r.number(child, "scaling", 1.0), r.where(child)});
    } else if (childName == "filter") {
      parseFilter(child, a, r);
      hasFilter = true;
    } else if (childName == "preconditioner") {
      parsePreconditioner(child, a, r);
    } else if (childName == "imvj-restart-mode") {
      const std::string type = r.text(child, "type", "RS-SVD");
      a.imvjRestart = type == "no-restart" ? ImvjRestart::None
                      : type == "RS-0"     ? ImvjRestart::Zero
                                           : ImvjRestart::SVD;
      a.imvjChunkSize = r.integer(child, "chunk-size", 8);
      a.imvjTruncation = r.number(child, "truncation-threshold", 1e-4);
      restartGiven = true;
      // reused-time-windows-at-restart belongs to RS-LS, which is refused: named in its hint.
      const std::string windows =
          type == "RS-LS"
              ? "; RS-LS would restart from the last " +
                    std::to_string(r.integer(child, "reused-time-windows-at-restart", 8)) +
                    " windows"
              : "";
      if (type == "RS-LS" || type == "RS-SLIDE")
        r.notSupported(child, "type", "imvj-restart-mode type=\"" + type + "\"",
                       "use \"RS-SVD\", \"RS-0\" or \"no-restart\"" + windows);
      if (buildsJacobian && type != "no-restart")
        r.diagnostics().report(r.where(child), childName, "type",
                               "always-build-jacobian=\"true\" needs no restart",
                               "use type=\"no-restart\", or leave always-build-jacobian out");
    }
  }
  // preCICE's defaults where the element is left out: IQN relaxes by 0.1 and filters with QR3
  // at 1e-2; Aitken starts from 0.5.
  if (quasiNewton) {
    if (!hasRelaxation)
      a.relaxation = 0.1;
    if (!hasFilter) {
      a.filter = FilterType::QR3;
      a.filterLimit = 1e-2;
    }
  }
  // IQN-IMVJ's own defaults (preCICE): fewer columns, no reused windows (the Jacobian carries the
  // past), RS-SVD every 8 windows without truncation unless <imvj-restart-mode> says otherwise.
  if (a.type == AccelerationType::IQNIMVJ) {
    if (!maxUsedGiven)
      a.maxUsedIterations = 20;
    if (!reusedGiven)
      a.timeWindowsReused = 0;
    if (buildsJacobian && !restartGiven)
      a.imvjRestart = ImvjRestart::None;
  }
  // preCICE requires the factor of constant relaxation; there is no sensible default.
  if (a.type == AccelerationType::Constant && !hasRelaxation)
    r.diagnostics().report(a.where, name, "", "requires a <relaxation value=\"...\"/> child",
                           "e.g. <relaxation value=\"0.5\"/>");
  return a;
}

} // namespace

CouplingSchemeConfig parseCouplingScheme(const xmlNode* node, NodeReader& r) {
  CouplingSchemeConfig s;
  s.type = schemeType(qualifiedName(node));
  s.where = r.where(node);
  s.participantsWhere = s.where;
  const xmlNode* minIterations = nullptr;
  AtMostOnce once;
  // preCICE sends substeps by default only where they can be used: in implicit and multi schemes.
  const bool substepsByDefault =
      s.type != SchemeType::SerialExplicit && s.type != SchemeType::ParallelExplicit;
  for (const xmlNode* child : elementChildren(node)) {
    const std::string name = qualifiedName(child);
    if (name == "exchange") {
      s.exchanges.push_back({r.text(child, "data"), r.text(child, "mesh"), r.text(child, "from"),
                             r.text(child, "to"), r.boolean(child, "initialize", false),
                             r.boolean(child, "substeps", substepsByDefault), r.where(child)});
    } else if (name == "participant") { // coupling-scheme:multi
      const std::string participant = r.text(child, "name");
      s.participants.push_back(participant);
      s.participantWheres.push_back(r.where(child));
      if (r.boolean(child, "control", false)) {
        if (!s.controller.empty())
          r.diagnostics().report(r.where(child), "participant", "control",
                                 "participants '" + s.controller + "' and '" + participant +
                                     "' both have control=\"yes\"",
                                 "a multi coupling scheme has exactly one controller");
        else
          s.controller = participant;
      }
      if (s.participants.size() == 1)
        s.participantsWhere = r.where(child);
    } else if (name.ends_with("convergence-measure")) {
      s.measures.push_back(parseMeasure(child, name, r));
    } else if (name.rfind("acceleration:", 0) == 0) {
      if (s.acceleration) {
        r.diagnostics().report(
            r.where(child), name, "", "a coupling scheme may have only one acceleration",
            "the first one is on line " + std::to_string(s.acceleration->where.line));
        continue;
      }
      s.acceleration = parseAcceleration(child, r);
    } else if (!once.first(child, r)) {
      continue;
    } else if (name == "participants") {
      s.first = r.text(child, "first");
      s.second = r.text(child, "second");
      s.participantsWhere = r.where(child);
    } else if (name == "max-time") {
      s.maxTime = r.number(child, "value", 0.0);
    } else if (name == "max-time-windows") {
      s.maxTimeWindows = r.integer(child, "value", 0);
    } else if (name == "time-window-size") {
      s.timeWindowSize = r.number(child, "value", -1.0);
      const std::string method = r.text(child, "method", "fixed");
      if (method != "fixed")
        r.notSupported(child, "method", "method=\"" + method + "\"",
                       "Tether uses a fixed time window size; use method=\"fixed\"");
    } else if (name == "min-iterations") {
      s.minIterations = r.integer(child, "value", 1);
      minIterations = child;
    } else if (name == "max-iterations") {
      s.maxIterations = r.integer(child, "value", -1);
    }
  }
  if (minIterations != nullptr && s.maxIterations > 0 && s.minIterations > s.maxIterations)
    r.diagnostics().report(r.where(minIterations), "min-iterations", "value",
                           "min-iterations (" + std::to_string(s.minIterations) +
                               ") is larger than max-iterations (" +
                               std::to_string(s.maxIterations) + ")",
                           "every time window would stop at max-iterations before reaching the "
                           "minimum");
  return s;
}

} // namespace tether::config
