<?xml version="1.0"?>
<!-- expect-line: 61 expect: "is the controller 'Fluid' of this multi coupling scheme" -->
<precice-configuration>
  <log enabled="false"/>
  <data:scalar name="Solid1-Fluid"/>
  <data:scalar name="Fluid-Solid1"/>
  <data:scalar name="Solid2-Fluid"/>
  <data:scalar name="Fluid-Solid2"/>
  <mesh name="Fluid-Mesh" dimensions="2"><use-data name="Fluid-Solid1"/><use-data name="Solid1-Fluid"/><use-data name="Fluid-Solid2"/><use-data name="Solid2-Fluid"/></mesh>
  <mesh name="Solid1-Mesh" dimensions="2"><use-data name="Solid1-Fluid"/><use-data name="Fluid-Solid1"/></mesh>
  <mesh name="Solid2-Mesh" dimensions="2"><use-data name="Solid2-Fluid"/><use-data name="Fluid-Solid2"/></mesh>
  <participant name="Fluid">
    <provide-mesh name="Fluid-Mesh"/>
    <receive-mesh name="Solid1-Mesh" from="Solid1"/>
    <mapping:nearest-neighbor direction="read" from="Solid1-Mesh" to="Fluid-Mesh" constraint="consistent"/>
    <mapping:nearest-neighbor direction="write" from="Fluid-Mesh" to="Solid1-Mesh" constraint="consistent"/>
    <receive-mesh name="Solid2-Mesh" from="Solid2"/>
    <mapping:nearest-neighbor direction="read" from="Solid2-Mesh" to="Fluid-Mesh" constraint="consistent"/>
    <mapping:nearest-neighbor direction="write" from="Fluid-Mesh" to="Solid2-Mesh" constraint="consistent"/>
    <write-data name="Fluid-Solid1" mesh="Fluid-Mesh"/>
    <read-data name="Solid1-Fluid" mesh="Fluid-Mesh"/>
    <write-data name="Fluid-Solid2" mesh="Fluid-Mesh"/>
    <read-data name="Solid2-Fluid" mesh="Fluid-Mesh"/>
  </participant>
  <participant name="Solid1">
    <provide-mesh name="Solid1-Mesh"/>
    <write-data name="Solid1-Fluid" mesh="Solid1-Mesh"/>
    <read-data name="Fluid-Solid1" mesh="Solid1-Mesh"/>
  </participant>
  <participant name="Solid2">
    <provide-mesh name="Solid2-Mesh"/>
    <write-data name="Solid2-Fluid" mesh="Solid2-Mesh"/>
    <read-data name="Fluid-Solid2" mesh="Solid2-Mesh"/>
  </participant>
  <m2n:sockets acceptor="Solid1" connector="Fluid" exchange-directory="."/>
  <m2n:sockets acceptor="Solid2" connector="Fluid" exchange-directory="."/>
  <coupling-scheme:multi>
    <participant name="Fluid" control="yes"/>
    <participant name="Solid1"/>
    <participant name="Solid2"/>
    <max-time-windows value="6"/>
    <time-window-size value="0.500000"/>
    <max-iterations value="40"/>
    <relative-convergence-measure data="Solid1-Fluid" mesh="Solid1-Mesh" limit="1e-13"/>
    <relative-convergence-measure data="Fluid-Solid1" mesh="Solid1-Mesh" limit="1e-13"/>
    <relative-convergence-measure data="Solid2-Fluid" mesh="Solid2-Mesh" limit="1e-13"/>
    <relative-convergence-measure data="Fluid-Solid2" mesh="Solid2-Mesh" limit="1e-13"/>
    <acceleration:IQN-ILS>
      <data name="Solid1-Fluid" mesh="Solid1-Mesh"/>
      <data name="Fluid-Solid1" mesh="Solid1-Mesh"/>
      <data name="Solid2-Fluid" mesh="Solid2-Mesh"/>
      <data name="Fluid-Solid2" mesh="Solid2-Mesh"/>
      <initial-relaxation value="0.5"/>
      <max-used-iterations value="20"/>
      <time-windows-reused value="0"/>
    </acceleration:IQN-ILS>
    <exchange data="Solid1-Fluid" mesh="Solid1-Mesh" from="Solid1" to="Fluid"/>
    <exchange data="Fluid-Solid1" mesh="Solid1-Mesh" from="Fluid" to="Solid1"/>
    <exchange data="Solid2-Fluid" mesh="Solid2-Mesh" from="Solid2" to="Fluid"/>
    <exchange data="Fluid-Solid2" mesh="Solid2-Mesh" from="Fluid" to="Solid2"/>
    <exchange data="Solid1-Fluid" mesh="Solid1-Mesh" from="Solid1" to="Solid2"/>
  </coupling-scheme:multi>
</precice-configuration>
