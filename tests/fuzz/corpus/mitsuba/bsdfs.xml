<!-- BSDFs: diffuse (RGB, a spectrum), conductor (a named metal: spectrad's, smooth; none: a mirror),
     roughconductor (GGX, anisotropic; Beckmann by default; Smith's separable masking), dielectric
     (named indices: int_ior / ext_ior; a number), twosided. -->
<scene version="3.0.0">
  <sensor type="perspective">
    <float name="fov" value="50"/>
    <string name="fov_axis" value="y"/>
    <transform name="to_world">
      <lookat origin="0, -5, 1.5" target="0, 0, 0.5" up="0, 0, 1"/>
    </transform>
    <film type="hdrfilm">
      <integer name="width" value="16"/>
      <integer name="height" value="12"/>
    </film>
  </sensor>
  <bsdf type="twosided" id="floor">
    <bsdf type="diffuse">
      <spectrum name="reflectance" value="360:0.2, 550:0.6, 830:0.3"/>
    </bsdf>
  </bsdf>
  <bsdf type="conductor" id="gold">
    <string name="material" value="Au"/>
  </bsdf>
  <bsdf type="roughconductor" id="brushed">
    <string name="distribution" value="ggx"/>
    <float name="alpha_u" value="0.2"/>
    <float name="alpha_v" value="0.05"/>
    <spectrum name="eta" value="360:0.2, 600:0.3, 830:0.4"/>
    <spectrum name="k" value="360:3, 600:3.5, 830:5"/>
  </bsdf>
  <shape type="sphere">
    <point name="center" x="-1.5" y="0" z="0.4"/>
    <float name="radius" value="0.4"/>
    <bsdf type="diffuse">
      <rgb name="reflectance" value="0.7, 0.2, 0.1"/>
    </bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="-0.5" y="0" z="0.4"/>
    <float name="radius" value="0.4"/>
    <ref id="gold"/>
  </shape>
  <shape type="sphere">
    <point name="center" x="0.5" y="0" z="0.4"/>
    <float name="radius" value="0.4"/>
    <ref id="brushed"/>
  </shape>
  <shape type="sphere">
    <point name="center" x="1.5" y="0" z="0.4"/>
    <float name="radius" value="0.4"/>
    <bsdf type="dielectric">
      <string name="int_ior" value="water"/>
      <string name="ext_ior" value="air"/>
    </bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="0" y="-1" z="0.2"/>
    <float name="radius" value="0.2"/>
    <bsdf type="roughconductor">
      <string name="material" value="Cu"/>
    </bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="0" y="1" z="0.3"/>
    <float name="radius" value="0.3"/>
    <bsdf type="conductor"/>
  </shape>
  <shape type="sphere">
    <point name="center" x="1" y="-1" z="0.2"/>
    <float name="radius" value="0.2"/>
    <bsdf type="dielectric">
      <float name="int_ior" value="1.6"/>
    </bsdf>
  </shape>
  <shape type="rectangle">
    <transform name="to_world">
      <scale value="3"/>
    </transform>
    <ref id="floor"/>
  </shape>
  <emitter type="directional">
    <vector name="direction" x="-1" y="1" z="-2"/>
    <spectrum name="irradiance" value="360:1, 830:1"/>
  </emitter>
</scene>
