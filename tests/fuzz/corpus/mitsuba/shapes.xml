<!-- Shapes and to_world: a sphere translated and scaled, a rectangle ([-1, 1]^2, spectrad's quad),
     a disk emitting downwards (flip_normals), a cube, an OBJ and a PLY mesh, a fov on the
     diagonal: 2 atan(tan(25 deg) x 12 / hypot(16, 12)) = 31.26160253301675 deg. -->
<scene version="3.0.0">
  <sensor type="perspective">
    <float name="fov" value="50"/>
    <string name="fov_axis" value="diagonal"/>
    <transform name="to_world">
      <lookat origin="0, -5, 2" target="0, 0, 0.5" up="0, 0, 1"/>
    </transform>
    <film type="hdrfilm">
      <integer name="width" value="16"/>
      <integer name="height" value="12"/>
    </film>
  </sensor>
  <shape type="sphere">
    <transform name="to_world">
      <scale value="0.5"/>
      <translate x="1" y="0" z="0.5"/>
    </transform>
  </shape>
  <shape type="rectangle">
    <transform name="to_world">
      <scale x="3" y="2" z="1"/>
    </transform>
  </shape>
  <shape type="disk">
    <boolean name="flip_normals" value="true"/>
    <transform name="to_world">
      <scale value="0.3"/>
      <translate z="2"/>
    </transform>
    <emitter type="area">
      <spectrum name="radiance" value="360:5, 830:5"/>
    </emitter>
  </shape>
  <shape type="cube">
    <transform name="to_world">
      <scale value="0.25"/>
      <translate x="-1" z="0.25"/>
    </transform>
  </shape>
  <shape type="obj">
    <string name="filename" value="quad.obj"/>
    <transform name="to_world">
      <translate y="1"/>
    </transform>
  </shape>
  <shape type="ply">
    <string name="filename" value="tri.ply"/>
    <transform name="to_world">
      <scale value="0.5"/>
      <translate x="-0.5" y="-1"/>
    </transform>
  </shape>
</scene>
