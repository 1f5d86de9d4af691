<!-- <include> reads a file's scene in place; a <default> of this file is used in the included one;
     emitters: a point light (spectrum and scale), a directional light whose direction is its
     to_world's +z, a blackbody area emitter. -->
<scene version="3.0.0">
  <default name="r" value="0.5"/>
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <string name="fov_axis" value="y"/>
    <transform name="to_world">
      <lookat origin="0, -4, 1" target="0, 0, 0.5" up="0, 0, 1"/>
    </transform>
    <film type="hdrfilm">
      <integer name="width" value="16"/>
      <integer name="height" value="12"/>
    </film>
  </sensor>
  <include filename="include-geometry.xml"/>
  <emitter type="point">
    <point name="position" x="1" y="-2" z="3"/>
    <spectrum name="intensity" filename="reflector.spd"/>
    <float name="scale" value="4"/>
  </emitter>
  <emitter type="directional">
    <transform name="to_world">
      <rotate x="1" angle="180"/>
    </transform>
    <spectrum name="irradiance" value="360:0.5, 830:1"/>
  </emitter>
</scene>
