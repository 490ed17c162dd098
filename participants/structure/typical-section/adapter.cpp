// The coupling adapter of the typical section. One interface vertex at the elastic axis,
// (x_ea, 0) in 2D or (x_ea, 0, 0) in 3D, carrying the rigid-body motion of the section; a
// node-to-element mapping (or nearest-neighbour) ties the fluid's wall to it. Signs
// (docs/reference/conventions.md, 2D frame x aft from the leading edge, y up):
//   written: Displacement = (0, -h[, 0])      h positive down       -> Displacement_y = -h
//            Rotation_z   = -alpha            alpha positive nose-up -> a +z rotation is nose-down
//   read:    L    =  Force_y   / span         lift positive up
//            M_ea = -Moment_z  / span         Moment about the vertex = about the elastic axis
// Rotation and Moment have one component (data:scalar) in 2D, as node-to-element requires
// (coupling-lib/src/mapping/NodeToElementMapping.hpp), and three (data:vector) in 3D.
#include "adapter.hpp"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <tether/Participant.hpp>

#include "section/SectionOutput.hpp"
#include "section/StandaloneRun.hpp"

namespace tether::structure {
namespace {

struct Row {
  double t, h, alpha, hDot, alphaDot, lift, moment;
};

Row rowOf(const SectionRun& run) {
  return {run.time(),        run.displacement()[0], run.displacement()[1],
          run.velocity()[0], run.velocity()[1],     run.lift(),
          run.moment()};
}

class Interface {
public:
  Interface(Participant& participant, const CouplingSettings& settings, double elasticAxisX)
      : p_(participant), c_(settings) {
    dimensions_ = p_.getMeshDimensions(c_.mesh);
    std::vector<double> position(dimensions_, 0.0);
    position[0] = elasticAxisX;
    vertex_[0] = p_.setMeshVertex(c_.mesh, position);
    rotationComponents_ = dimensions_ == 3 ? 3 : 1;
    check(c_.displacement, dimensions_, "a data:vector");
    check(c_.force, dimensions_, "a data:vector");
    const char* rotational = dimensions_ == 3 ? "a data:vector in 3D" : "a data:scalar in 2D";
    check(c_.rotation, rotationComponents_, rotational);
    check(c_.moment, rotationComponents_, rotational);
  }

  void writeMotion(const SectionRun& run) {
    std::vector<double> u(dimensions_, 0.0), theta(rotationComponents_, 0.0);
    u[1] = -run.displacement()[0];                           // Displacement_y = -h
    theta[rotationComponents_ - 1] = -run.displacement()[1]; // Rotation_z = -alpha
    p_.writeData(c_.mesh, c_.displacement, vertex_, u);
    p_.writeData(c_.mesh, c_.rotation, vertex_, theta);
  }

  // (L, M_ea) per unit span at relativeReadTime.
  std::pair<double, double> readLoads(double relativeReadTime) const {
    std::vector<double> f(dimensions_, 0.0), m(rotationComponents_, 0.0);
    p_.readData(c_.mesh, c_.force, vertex_, relativeReadTime, f);
    p_.readData(c_.mesh, c_.moment, vertex_, relativeReadTime, m);
    return {f[1] / c_.span, -m[rotationComponents_ - 1] / c_.span};
  }

private:
  void check(const std::string& data, int expected, const char* kind) const {
    const int found = p_.getDataDimensions(c_.mesh, data);
    if (found != expected)
      throw std::runtime_error("coupling: data '" + data + "' on mesh '" + c_.mesh + "' must be " +
                               kind + " with " + std::to_string(expected) + " components for a " +
                               std::to_string(dimensions_) + "D mesh, it has " +
                               std::to_string(found));
  }

  Participant& p_;
  const CouplingSettings& c_;
  int dimensions_ = 2, rotationComponents_ = 1;
  VertexID vertex_[1] = {0};
};

} // namespace

void runCoupled(const SectionSetup& setup, std::ostream& log) {
  SectionRun run = makeSectionRun(setup);
  printSummary(log, run);
  SectionCsv csv(setup.csv);
  // A prescribed signal: the motion and the loads answering it, for tether-flutter rom. The first
  // loads read in a window are the flow's answer to the motion of the window before (its last
  // solve in that window saw that motion, which no iteration changes): in explicit and implicit
  // schemes alike, whichever participant goes first. So each window's first read completes the
  // record's row of the window before.
  std::unique_ptr<SectionForcedRecord> record;
  if (run.prescribedSignal())
    record = std::make_unique<SectionForcedRecord>(forcedRecordPath(setup.csv), run.section());
  bool windowStart = true;
  Participant participant(setup.coupling.participant, setup.coupling.configuration, 0, 1);
  Interface interface(participant, setup.coupling, run.section().elasticAxisX());

  const auto loadsAt = [&](double t) {
    return std::pair{setup.loads.liftAt(t), setup.loads.momentAt(t)};
  };
  // The motion at t = 0 does not depend on the loads; initialize again once they are known.
  run.initialize(loadsAt(0).first, loadsAt(0).second);
  if (participant.requiresInitialData())
    interface.writeMotion(run);
  participant.initialize();
  {
    const auto [lift, moment] = interface.readLoads(0.0);
    run.initialize(lift + loadsAt(0).first, moment + loadsAt(0).second);
  }
  csv.write(run);

  SectionRun::Checkpoint saved = run.checkpoint();
  std::vector<Row> window; // rows of the current window, written once it is accepted
  int windows = 0, iterations = 0;
  while (participant.isCouplingOngoing()) {
    if (participant.requiresWritingCheckpoint()) {
      saved = run.checkpoint();
      window.clear();
    }
    // A fixed-step integrator: the window must hold whole steps (dt may subcycle it).
    const double dt = run.dt();
    const double remaining = participant.getMaxTimeStepSize();
    if (remaining < dt * (1.0 - 1e-9))
      throw std::runtime_error("coupling: the time window leaves " + std::to_string(remaining) +
                               " s, less than the structural step " + std::to_string(dt) +
                               " s; make the time-window size a multiple of time.dt");
    // The load at t_{n+1}: during the forced phase it is only recorded (SectionRun).
    const auto [lift, moment] = interface.readLoads(dt);
    if (record && windowStart)
      record->write(run.time(), run.displacement()[0], run.displacement()[1], lift, moment);
    windowStart = false;
    const auto extra = loadsAt(run.time() + dt);
    run.advance(lift + extra.first, moment + extra.second);
    window.push_back(rowOf(run));
    interface.writeMotion(run);
    participant.advance(dt);
    ++iterations;
    if (participant.requiresReadingCheckpoint()) {
      run.restore(saved);
      window.clear();
    } else if (participant.isTimeWindowComplete()) { // not after a sub-step inside the window
      for (const Row& r : window)
        csv.write(r.t, r.h, r.alpha, r.hDot, r.alphaDot, r.lift, r.moment);
      windowStart = true;
      window.clear();
      ++windows;
      if (setup.printEvery > 0 && windows % setup.printEvery == 0)
        printProgress(log, run, 0);
    }
  }
  participant.finalize();
  printProgress(log, run, 0);
  log << windows << " time windows, " << iterations << " structural solves; wrote " << setup.csv
      << (record ? " and " + record->path() : std::string()) << '\n';
}

} // namespace tether::structure
