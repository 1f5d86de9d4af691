<!-- Textures: a bitmap on an OBJ (flip_tex_coords: Mitsuba turns v over, and so is spectrad's
     texture space the OBJ's), nearest texels, u repeated twice (to_uv); a checkerboard on a
     sphere (2 x 2 checks per unit of Mitsuba's (u, v), color0 where both halves agree). -->
<scene version="3.0.0">
  <sensor type="perspective">
    <float name="fov" value="45"/>
    <string name="fov_axis" value="y"/>
    <transform name="to_world">
      <lookat origin="0, -4, 1" target="0, 0, 0.5" up="0, 0, 1"/>
    </transform>
    <film type="hdrfilm">
      <integer name="width" value="16"/>
      <integer name="height" value="12"/>
    </film>
  </sensor>
  <texture type="bitmap" id="grid">
    <string name="filename" value="grid.png"/>
    <string name="filter_type" value="nearest"/>
    <transform name="to_uv">
      <scale x="2" y="1"/>
    </transform>
  </texture>
  <shape type="obj">
    <string name="filename" value="quad.obj"/>
    <transform name="to_world">
      <scale value="2"/>
    </transform>
    <bsdf type="diffuse">
      <ref name="reflectance" id="grid"/>
    </bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="0" y="-1" z="0.3"/>
    <float name="radius" value="0.3"/>
    <bsdf type="diffuse">
      <texture type="checkerboard" name="reflectance">
        <rgb name="color0" value="0.8, 0.1, 0.1"/>
        <rgb name="color1" value="0.1, 0.1, 0.8"/>
        <transform name="to_uv">
          <scale x="4" y="2"/>
        </transform>
      </texture>
    </bsdf>
  </shape>
  <emitter type="constant">
    <spectrum name="radiance" value="0.02"/>
  </emitter>
</scene>
