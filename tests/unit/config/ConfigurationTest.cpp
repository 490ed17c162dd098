// Reading valid configurations into the structs of Configuration.hpp.
#include "config/Configuration.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using namespace tether::config;

std::string validConfig(const std::string& name) {
  return (fs::path(TETHER_SOURCE_DIR) / "tests/configs/valid" / name).string();
}

TEST(Configuration, ReadsEveryFieldOfAFullFeaturedFile) {
  const std::string file = validConfig("parallel-implicit-iqn.xml");
  const Configuration c = parseConfiguration(file);
  EXPECT_EQ(c.file, file);

  EXPECT_TRUE(c.log.enabled);
  ASSERT_EQ(c.log.sinks.size(), 2u);
  EXPECT_EQ(c.log.sinks[0].type, "file");
  EXPECT_EQ(c.log.sinks[0].output, "tether.log");
  EXPECT_EQ(c.log.sinks[0].filter, "%Severity% > info");
  EXPECT_EQ(c.log.sinks[0].format, "%Message%");
  EXPECT_FALSE(c.log.sinks[0].enabled);
  EXPECT_EQ(c.log.sinks[1].type, "stream");
  EXPECT_EQ(c.log.sinks[1].output, "stderr");
  EXPECT_TRUE(c.log.sinks[1].enabled);
  EXPECT_EQ(c.log.where.line, 3);
  EXPECT_EQ(c.log.sinks[1].where.line, 5);

  EXPECT_EQ(c.profiling.mode, "all");
  EXPECT_EQ(c.profiling.directory, "profiles");
  EXPECT_EQ(c.profiling.flushEvery, 10);
  EXPECT_TRUE(c.profiling.synchronize);
  EXPECT_EQ(c.profiling.where.line, 7);

  ASSERT_EQ(c.data.size(), 2u);
  EXPECT_EQ(c.data[0].name, "Force");
  EXPECT_TRUE(c.data[0].isVector);
  EXPECT_EQ(c.data[0].waveformDegree, 1);
  EXPECT_EQ(c.data[0].where.line, 8);
  EXPECT_EQ(c.data[0].where.file, file);
  EXPECT_EQ(c.data[1].where.line, 9);

  ASSERT_EQ(c.meshes.size(), 2u);
  EXPECT_EQ(c.meshes[0].name, "Fluid-Mesh");
  EXPECT_EQ(c.meshes[0].dimensions, 3);
  EXPECT_EQ(c.meshes[0].useData, (std::vector<std::string>{"Force", "Displacement"}));
  ASSERT_EQ(c.meshes[0].useDataWhere.size(), 2u);
  EXPECT_EQ(c.meshes[0].useDataWhere[1].line, 12);
  EXPECT_EQ(c.meshes[0].where.line, 10);

  ASSERT_EQ(c.participants.size(), 2u);
  const ParticipantConfig& fluid = c.participants[0];
  EXPECT_EQ(fluid.name, "Fluid");
  EXPECT_EQ(fluid.where.line, 18);
  EXPECT_EQ(fluid.provideMeshes, (std::vector<std::string>{"Fluid-Mesh"}));
  EXPECT_EQ(fluid.provideMeshesWhere.at(0).line, 19);
  ASSERT_EQ(fluid.receiveMeshes.size(), 1u);
  EXPECT_EQ(fluid.receiveMeshes[0].mesh, "Solid-Mesh");
  EXPECT_EQ(fluid.receiveMeshes[0].from, "Solid");
  EXPECT_FALSE(fluid.receiveMeshes[0].apiAccess);
  EXPECT_DOUBLE_EQ(fluid.receiveMeshes[0].safetyFactor, 0.1);
  EXPECT_EQ(fluid.receiveMeshes[0].geometricFilter, "no-filter");
  EXPECT_EQ(fluid.receiveMeshes[0].where.line, 20);
  ASSERT_EQ(fluid.writeData.size(), 1u);
  EXPECT_EQ(fluid.writeData[0].data, "Force");
  EXPECT_EQ(fluid.writeData[0].mesh, "Fluid-Mesh");
  EXPECT_EQ(fluid.writeData[0].where.line, 21);
  ASSERT_EQ(fluid.readData.size(), 1u);
  EXPECT_EQ(fluid.readData[0].data, "Displacement");
  EXPECT_EQ(fluid.readData[0].where.line, 22);
  ASSERT_EQ(fluid.mappings.size(), 2u);
  EXPECT_EQ(fluid.mappings[0].method, "nearest-neighbor");
  EXPECT_EQ(fluid.mappings[0].direction, MappingDirection::Write);
  EXPECT_EQ(fluid.mappings[0].constraint, MappingConstraint::Conservative);
  EXPECT_EQ(fluid.mappings[0].from, "Fluid-Mesh");
  EXPECT_EQ(fluid.mappings[0].to, "Solid-Mesh");
  EXPECT_EQ(fluid.mappings[0].where.line, 23);
  EXPECT_EQ(fluid.mappings[1].direction, MappingDirection::Read);
  EXPECT_EQ(fluid.mappings[1].constraint, MappingConstraint::Consistent);
  ASSERT_EQ(fluid.exports.size(), 2u);
  EXPECT_EQ(fluid.exports[0].type, "vtu");
  EXPECT_EQ(fluid.exports[0].directory, "out");
  EXPECT_EQ(fluid.exports[0].everyNTimeWindows, 5);
  EXPECT_TRUE(fluid.exports[0].everyIteration);
  EXPECT_EQ(fluid.exports[1].type, "csv");
  EXPECT_EQ(fluid.exports[1].directory, ".");
  EXPECT_EQ(fluid.exports[1].everyNTimeWindows, 1);
  EXPECT_FALSE(fluid.exports[1].everyIteration);
  EXPECT_EQ(fluid.exports[1].where.line, 26);
  ASSERT_EQ(fluid.watchPoints.size(), 1u);
  EXPECT_EQ(fluid.watchPoints[0].name, "Tip");
  EXPECT_EQ(fluid.watchPoints[0].mesh, "Fluid-Mesh");
  EXPECT_EQ(fluid.watchPoints[0].coordinate, (std::vector<double>{0.5, 0.25, 0.0}));
  EXPECT_EQ(fluid.watchPoints[0].where.line, 27);
  EXPECT_EQ(c.participants[1].exports.at(0).type, "vtk");

  ASSERT_EQ(c.m2ns.size(), 1u);
  const M2NConfig& m2n = c.m2ns[0];
  EXPECT_EQ(m2n.type, M2NType::Sockets);
  EXPECT_EQ(m2n.acceptor, "Fluid");
  EXPECT_EQ(m2n.connector, "Solid");
  EXPECT_EQ(m2n.exchangeDirectory, "..");
  EXPECT_EQ(m2n.network, "eth0");
  EXPECT_EQ(m2n.port, 5000);
  EXPECT_TRUE(m2n.enforceGatherScatter);
  EXPECT_TRUE(m2n.useTwoLevelInitialization);
  EXPECT_EQ(m2n.where.line, 35);
  EXPECT_EQ(c.findM2N("Solid", "Fluid"), &m2n);
  EXPECT_EQ(c.findM2N("Solid", "Nobody"), nullptr);

  ASSERT_EQ(c.couplingSchemes.size(), 1u);
  const CouplingSchemeConfig& s = c.couplingSchemes[0];
  EXPECT_EQ(s.type, SchemeType::ParallelImplicit);
  EXPECT_TRUE(s.isImplicit());
  EXPECT_FALSE(s.isSerial());
  EXPECT_EQ(s.first, "Fluid");
  EXPECT_EQ(s.second, "Solid");
  EXPECT_EQ(s.where.line, 36);
  EXPECT_EQ(s.participantsWhere.line, 37);
  ASSERT_TRUE(s.maxTime.has_value());
  EXPECT_DOUBLE_EQ(*s.maxTime, 1.0);
  EXPECT_FALSE(s.maxTimeWindows.has_value());
  EXPECT_DOUBLE_EQ(s.timeWindowSize, 0.01);
  EXPECT_EQ(s.maxIterations, 50);
  EXPECT_EQ(s.minIterations, 1);
  ASSERT_EQ(s.exchanges.size(), 2u);
  EXPECT_EQ(s.exchanges[0].data, "Force");
  EXPECT_EQ(s.exchanges[0].mesh, "Solid-Mesh");
  EXPECT_EQ(s.exchanges[0].from, "Fluid");
  EXPECT_EQ(s.exchanges[0].to, "Solid");
  EXPECT_FALSE(s.exchanges[0].initialize);
  EXPECT_TRUE(s.exchanges[0].substeps);
  EXPECT_EQ(s.exchanges[0].where.line, 42);
  EXPECT_TRUE(s.exchanges[1].initialize);
  EXPECT_FALSE(s.exchanges[1].substeps);
  ASSERT_EQ(s.measures.size(), 2u);
  EXPECT_EQ(s.measures[0].type, MeasureType::Relative);
  EXPECT_DOUBLE_EQ(s.measures[0].limit, 1e-4);
  EXPECT_FALSE(s.measures[0].strict);
  EXPECT_EQ(s.measures[1].type, MeasureType::Absolute);
  EXPECT_TRUE(s.measures[1].strict);
  EXPECT_EQ(s.measures[1].where.line, 45);
  ASSERT_TRUE(s.acceleration.has_value());
  const AccelerationConfig& a = *s.acceleration;
  EXPECT_EQ(a.type, AccelerationType::IQNILS);
  EXPECT_EQ(a.where.line, 46);
  ASSERT_EQ(a.data.size(), 2u);
  EXPECT_EQ(a.data[0].data, "Displacement");
  EXPECT_EQ(a.data[0].mesh, "Solid-Mesh");
  EXPECT_DOUBLE_EQ(a.data[0].scaling, 2.0);
  EXPECT_DOUBLE_EQ(a.data[1].scaling, 1.0);
  EXPECT_EQ(a.data[1].where.line, 48);
  EXPECT_EQ(a.preconditioner, PreconditionerType::Value);
  EXPECT_EQ(a.preconditionerFreezeAfter, 10);
  EXPECT_EQ(a.filter, FilterType::QR1);
  EXPECT_DOUBLE_EQ(a.filterLimit, 1e-6);
  EXPECT_DOUBLE_EQ(a.relaxation, 0.1);
  EXPECT_TRUE(a.enforceInitialRelaxation);
  EXPECT_EQ(a.maxUsedIterations, 30);
  EXPECT_EQ(a.timeWindowsReused, 5);
  ASSERT_EQ(c.findCouplingSchemesOf("Solid").size(), 1u);
  EXPECT_EQ(c.findCouplingSchemesOf("Solid").front(), &s);
}

TEST(Configuration, AppliesTheSchemaDefaults) {
  const Configuration c = parseConfiguration(validConfig("solverdummies.xml"));
  const ReceiveMeshConfig& r = c.findParticipant("SolverTwo")->receiveMeshes.at(0);
  EXPECT_FALSE(r.apiAccess);
  EXPECT_DOUBLE_EQ(r.safetyFactor, 0.5);
  EXPECT_EQ(r.geometricFilter, "on-secondary-ranks");
  EXPECT_EQ(c.profiling.mode, "fundamental");
  EXPECT_EQ(c.m2ns.at(0).network, "lo");
  EXPECT_EQ(c.m2ns.at(0).port, 0);
  const CouplingSchemeConfig& s = c.couplingSchemes.at(0);
  EXPECT_EQ(s.type, SchemeType::SerialImplicit);
  EXPECT_EQ(s.maxTimeWindows, 2);
  EXPECT_EQ(s.minIterations, 2);
  EXPECT_FALSE(s.acceleration.has_value());
  EXPECT_EQ(c.log.sinks.at(0).type, "stream");
  EXPECT_EQ(c.log.sinks.at(0).format, "---[tether] %Severity% %Message%");

  const Configuration aitken = parseConfiguration(validConfig("two-dimensional-aitken.xml"));
  const AccelerationConfig& a = *aitken.couplingSchemes.at(0).acceleration;
  EXPECT_EQ(a.type, AccelerationType::Aitken);
  EXPECT_DOUBLE_EQ(a.relaxation, 0.3);
  EXPECT_EQ(aitken.meshes.at(0).dimensions, 2);
  EXPECT_EQ(aitken.m2ns.at(0).type, M2NType::MpiMultiplePorts);
  EXPECT_EQ(aitken.couplingSchemes.at(0).measures.at(1).type, MeasureType::AbsoluteOrRelative);
  EXPECT_DOUBLE_EQ(aitken.couplingSchemes.at(0).measures.at(1).absLimit, 1e-6);
  EXPECT_DOUBLE_EQ(aitken.couplingSchemes.at(0).measures.at(1).relLimit, 1e-3);
  EXPECT_TRUE(aitken.couplingSchemes.at(0).measures.at(1).suffices);
}

class ValidConfig : public testing::TestWithParam<std::string> {};

TEST_P(ValidConfig, ValidatesWithoutErrors) {
  const std::vector<tether::ConfigError> errors = validateConfiguration(validConfig(GetParam()));
  for (const tether::ConfigError& e : errors)
    ADD_FAILURE() << e.what();
  EXPECT_NO_THROW(parseConfiguration(validConfig(GetParam())));
}

INSTANTIATE_TEST_SUITE_P(Files, ValidConfig,
                         testing::Values("solverdummies.xml", "parallel-implicit-iqn.xml",
                                         "serial-explicit.xml", "two-dimensional-aitken.xml",
                                         "constant-relaxation.xml"),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string name = fs::path(info.param).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch)))
                               ch = '_';
                           return name;
                         });

TEST(Configuration, ValidateChecksTheParticipantArgument) {
  const std::vector<tether::ConfigError> errors =
      validateConfiguration(validConfig("solverdummies.xml"), "SolverTwoo");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(std::string(errors[0].what()).find("did you mean 'SolverTwo'?"), std::string::npos)
      << errors[0].what();
  EXPECT_TRUE(validateConfiguration(validConfig("solverdummies.xml"), "SolverOne").empty());
}

TEST(Configuration, ValidateCollectsSeveralErrors) {
  const fs::path file = fs::temp_directory_path() / "tether-config-several-errors.xml";
  std::ofstream(file) << "<?xml version=\"1.0\"?>\n<precice-configuration>\n"
                         "  <mesh name=\"A\" dimensions=\"4\"/>\n"
                         "  <mesh nam=\"B\" dimensions=\"3\"/>\n"
                         "  <mapping:nearest-neighbor-gradient/>\n"
                         "</precice-configuration>\n";
  const std::vector<tether::ConfigError> errors = validateConfiguration(file.string());
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0].line(), 5); // unsupported features are reported first
  EXPECT_NE(std::string(errors[0].what()).find("not supported yet"), std::string::npos);
  EXPECT_EQ(errors[1].line(), 3);
  EXPECT_EQ(errors[1].attribute(), "dimensions");
  EXPECT_EQ(errors[2].line(), 4);
  EXPECT_NE(std::string(errors[2].what()).find("did you mean 'name'?"), std::string::npos);
  EXPECT_EQ(errors[3].attribute(), "name");
  fs::remove(file);
}

TEST(Configuration, MissingFileIsAConfigError) {
  EXPECT_THROW(parseConfiguration("/nonexistent/tether.xml"), tether::ConfigError);
}

} // namespace

TEST(Configuration, FindsEveryCouplingSchemeOfAParticipant) {
  const Configuration c = parseConfiguration(validConfig("chain-of-schemes.xml"));
  const auto middle = c.findCouplingSchemesOf("Middle");
  ASSERT_EQ(middle.size(), 2u);
  EXPECT_EQ(middle[0]->second, "Middle");
  EXPECT_EQ(middle[1]->first, "Middle");
  EXPECT_EQ(c.findCouplingSchemesOf("Left").size(), 1u);
  EXPECT_TRUE(c.findCouplingSchemesOf("Nobody").empty());
}

TEST(Configuration, ReadsDirectAccessAsTheDeprecatedNameOfApiAccess) {
  const Configuration c = parseConfiguration(validConfig("deprecated-direct-access.xml"));
  EXPECT_TRUE(c.findParticipant("Middle")->receiveMeshes.at(0).apiAccess);
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("deprecated-direct-access.xml:19:"), std::string::npos);
  EXPECT_NE(c.warnings[0].find("'api-access'"), std::string::npos);
  EXPECT_TRUE(parseConfiguration(validConfig("chain-of-schemes.xml")).warnings.empty());
}

TEST(Configuration, ReadsBooleansAsPreciceDoes) {
  const Configuration c = parseConfiguration(validConfig("multi-coupling.xml")); // control="yes"
  EXPECT_EQ(c.couplingSchemes.at(0).controller, "Fluid");
}

TEST(Configuration, WarnsAboutDataWrittenButNeverExchanged) {
  const Configuration c = parseConfiguration(validConfig("data-written-never-exchanged.xml"));
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("data-written-never-exchanged.xml:23:"), std::string::npos);
  EXPECT_NE(c.warnings[0].find("'Data-Three'"), std::string::npos);
  EXPECT_NE(c.warnings[0].find("is never exchanged"), std::string::npos);
}
