<?xml version="1.0" encoding="UTF-8" ?>
<!-- expect-line: 52 expect: "imvj-restart-mode type="RS-LS" is not supported yet" -->
<precice-configuration experimental="false">
  <log enabled="true">
    <sink type="file" output="tether.log" filter="%Severity% > info" format="%Message%" enabled="false" />
    <sink type="stream" output="stderr" />
  </log>
  <profiling mode="all" directory="profiles" flush-every="10" synchronize="true" />
  <data:vector name="Force" waveform-degree="1" />
  <data:vector name="Displacement" />
  <mesh name="Fluid-Mesh" dimensions="3">
    <use-data name="Force" />
    <use-data name="Displacement" />
  </mesh>
  <mesh name="Solid-Mesh" dimensions="3">
    <use-data name="Force" />
    <use-data name="Displacement" />
  </mesh>
  <participant name="Fluid">
    <provide-mesh name="Fluid-Mesh" />
    <receive-mesh name="Solid-Mesh" from="Solid" api-access="false" safety-factor="0.1" geometric-filter="no-filter" />
    <write-data name="Force" mesh="Fluid-Mesh" />
    <read-data name="Displacement" mesh="Fluid-Mesh" />
    <mapping:nearest-neighbor direction="write" from="Fluid-Mesh" to="Solid-Mesh" constraint="conservative" />
    <mapping:nearest-neighbor direction="read" from="Solid-Mesh" to="Fluid-Mesh" constraint="consistent" />
    <export:vtu directory="out" every-n-time-windows="5" every-iteration="true" />
    <export:csv />
    <watch-point name="Tip" mesh="Fluid-Mesh" coordinate="0.5;0.25;0.0" />
  </participant>
  <participant name="Solid">
    <provide-mesh name="Solid-Mesh" />
    <write-data name="Displacement" mesh="Solid-Mesh" />
    <read-data name="Force" mesh="Solid-Mesh" />
    <export:vtk />
  </participant>
  <m2n:sockets acceptor="Fluid" connector="Solid" exchange-directory=".." network="eth0" port="5000" enforce-gather-scatter="true" use-two-level-initialization="true" />
  <coupling-scheme:parallel-implicit>
    <participants first="Fluid" second="Solid" />
    <max-time value="1.0" />
    <time-window-size value="0.01" method="fixed" />
    <max-iterations value="50" />
    <min-iterations value="1" />
    <exchange data="Force" mesh="Solid-Mesh" from="Fluid" to="Solid" />
    <exchange data="Displacement" mesh="Solid-Mesh" from="Solid" to="Fluid" initialize="true" substeps="false" />
    <relative-convergence-measure data="Displacement" mesh="Solid-Mesh" limit="1e-4" />
    <absolute-convergence-measure data="Force" mesh="Solid-Mesh" limit="1e-2" strict="true" />
    <acceleration:IQN-IMVJ always-build-jacobian="false" reduced-time-grid="true">
      <data name="Displacement" mesh="Solid-Mesh" />
      <data name="Force" mesh="Solid-Mesh" />
      <preconditioner type="residual-sum" update-on-threshold="false" />
      <filter type="QR3" limit="1e-3" />
      <imvj-restart-mode type="RS-LS" reused-time-windows-at-restart="4" />
    </acceleration:IQN-IMVJ>
  </coupling-scheme:parallel-implicit>
</precice-configuration>
