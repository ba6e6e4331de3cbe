<?xml version="1.0" encoding="UTF-8"?>
<!-- A small Raytrix-style calibration written for lfview's tests (not from a
     camera): a 640 x 480 sensor, lenses 23.2 pixels across, the array turned
     by pi/2 plus 0.0025 rad, three lens types. -->
<RayCalibData version="1.0">
  <offset units="pix">
    <x>-10.7</x>
    <y>4.66</y>
  </offset>
  <diameter units="pix">23.2</diameter>
  <rotation units="rad">1.5733</rotation>
  <lens_border units="pix">1.0</lens_border>
  <lens_type id="0">
    <offset><x>0</x><y>0</y></offset>
    <depth_range><min>1.0</min><max>3.2</max></depth_range>
  </lens_type>
  <lens_type id="1">
    <offset><x>1</x><y>0</y></offset>
    <depth_range><min>2.9</min><max>4.5</max></depth_range>
  </lens_type>
  <lens_type id="2">
    <offset><x>-1</x><y>0</y></offset>
    <depth_range><min>4.2</min><max>100</max></depth_range>
  </lens_type>
</RayCalibData>
