<scene version="3.0.0">
  <shape type="sphere">
    <float name="radius" value="$r"/>
    <bsdf type="diffuse">
      <rgb name="reflectance" value="0.2, 0.6, 0.3"/>
    </bsdf>
  </shape>
  <shape type="rectangle">
    <transform name="to_world">
      <scale value="0.3"/>
      <rotate x="1" angle="180"/>
      <translate z="2"/>
    </transform>
    <emitter type="area">
      <spectrum type="blackbody" name="radiance">
        <float name="temperature" value="3000"/>
      </spectrum>
    </emitter>
  </shape>
</scene>
