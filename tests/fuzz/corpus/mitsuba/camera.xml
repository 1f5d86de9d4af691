<!-- The perspective sensor: a lookat to_world (Mitsuba's camera is right-handed), fov on the x
     axis by default: spectrad's vertical fov is 2 atan(tan(20 deg) x 12 / 16) = 30.5369432627651
     deg (computed in Python); defaults substituted; the sampler's sample_count is the spp, the
     integrator's max_depth N is N - 2 bounces. -->
<scene version="3.0.0">
  <default name="spp" value="6"/>
  <integrator type="path">
    <integer name="max_depth" value="5"/>
  </integrator>
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <transform name="to_world">
      <lookat origin="0, -4, 1" target="0, 0, 0.5" up="0, 0, 1"/>
    </transform>
    <sampler type="independent">
      <integer name="sample_count" value="$spp"/>
    </sampler>
    <film type="hdrfilm">
      <integer name="width" value="16"/>
      <integer name="height" value="12"/>
      <rfilter type="gaussian"/>
    </film>
  </sensor>
  <shape type="sphere">
    <float name="radius" value="0.5"/>
  </shape>
  <shape type="sphere">
    <point name="center" x="0.75" y="0" z="0"/>
    <float name="radius" value="0.25"/>
  </shape>
  <emitter type="point">
    <point name="position" value="1, -2, 3"/>
    <spectrum name="intensity" value="360:2, 830:2"/>
  </emitter>
</scene>
