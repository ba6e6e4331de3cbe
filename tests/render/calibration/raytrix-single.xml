<?xml version="1.0" encoding="UTF-8"?>
<!-- lfview test calibration: one lens type, rows staggered, turned by 0.01 rad. -->
<RayCalibData version="1.0">
  <offset units="pix"><x>2.5</x><y>-1.25</y></offset>
  <diameter units="pix">30</diameter>
  <rotation units="rad">0.01</rotation>
</RayCalibData>
