<?xml version="1.0"?>
<!-- expect-line: 61 expect: "a received field may be exchanged in one coupling scheme only" -->
<precice-configuration>
  <log enabled="false"/>
  <data:scalar name="Left-Middle"/>
  <data:scalar name="Middle-Left"/>
  <data:scalar name="Middle-Right"/>
  <data:scalar name="Right-Middle"/>
  <mesh name="Left-Mesh" dimensions="2"><use-data name="Left-Middle"/><use-data name="Middle-Left"/></mesh>
  <mesh name="Middle-Mesh" dimensions="2"><use-data name="Middle-Left"/><use-data name="Left-Middle"/><use-data name="Middle-Right"/><use-data name="Right-Middle"/></mesh>
  <mesh name="Right-Mesh" dimensions="2"><use-data name="Right-Middle"/><use-data name="Middle-Right"/></mesh>
  <participant name="Left">
    <provide-mesh name="Left-Mesh"/>
    <receive-mesh name="Middle-Mesh" from="Middle" api-access="true"/>
    <write-data name="Left-Middle" mesh="Left-Mesh"/>
    <read-data name="Middle-Left" mesh="Left-Mesh"/>
  </participant>
  <participant name="Middle">
    <provide-mesh name="Middle-Mesh"/>
    <receive-mesh name="Left-Mesh" from="Left"/>
    <mapping:nearest-neighbor direction="read" from="Left-Mesh" to="Middle-Mesh" constraint="consistent"/>
    <mapping:nearest-neighbor direction="write" from="Middle-Mesh" to="Left-Mesh" constraint="consistent"/>
    <write-data name="Middle-Left" mesh="Middle-Mesh"/>
    <read-data name="Left-Middle" mesh="Middle-Mesh"/>
    <write-data name="Middle-Right" mesh="Middle-Mesh"/>
    <read-data name="Right-Middle" mesh="Middle-Mesh"/>
  </participant>
  <participant name="Right">
    <provide-mesh name="Right-Mesh"/>
    <receive-mesh name="Middle-Mesh" from="Middle"/>
    <mapping:nearest-neighbor direction="read" from="Middle-Mesh" to="Right-Mesh" constraint="consistent"/>
    <mapping:nearest-neighbor direction="write" from="Right-Mesh" to="Middle-Mesh" constraint="consistent"/>
    <write-data name="Right-Middle" mesh="Right-Mesh"/>
    <read-data name="Middle-Right" mesh="Right-Mesh"/>
  </participant>
  <m2n:sockets acceptor="Left" connector="Middle" exchange-directory="."/>
  <m2n:sockets acceptor="Middle" connector="Right" exchange-directory="."/>
  <coupling-scheme:serial-explicit>
    <participants first="Left" second="Middle"/>
    <max-time-windows value="6"/>
    <time-window-size value="0.500000"/>
    <exchange data="Left-Middle" mesh="Left-Mesh" from="Left" to="Middle"/>
    <exchange data="Middle-Left" mesh="Left-Mesh" from="Middle" to="Left"/>
    <exchange data="Left-Middle" mesh="Middle-Mesh" from="Left" to="Middle"/>
  </coupling-scheme:serial-explicit>
  <coupling-scheme:serial-implicit>
    <participants first="Middle" second="Right"/>
    <max-time-windows value="6"/>
    <time-window-size value="0.500000"/>
    <max-iterations value="40"/>
    <relative-convergence-measure data="Middle-Right" mesh="Middle-Mesh" limit="1e-13"/>
    <relative-convergence-measure data="Right-Middle" mesh="Middle-Mesh" limit="1e-13"/>
    <acceleration:IQN-ILS>
      <data name="Right-Middle" mesh="Middle-Mesh"/>
      <initial-relaxation value="0.5"/>
      <max-used-iterations value="20"/>
      <time-windows-reused value="0"/>
    </acceleration:IQN-ILS>
    <exchange data="Middle-Right" mesh="Middle-Mesh" from="Middle" to="Right"/>
    <exchange data="Right-Middle" mesh="Middle-Mesh" from="Right" to="Middle"/>
    <exchange data="Left-Middle" mesh="Middle-Mesh" from="Middle" to="Right"/>
  </coupling-scheme:serial-implicit>
</precice-configuration>
