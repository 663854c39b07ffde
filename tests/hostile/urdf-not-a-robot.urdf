<?xml version="1.0"?>
<!-- an XML document that is not a URDF -->
<svg width="10" height="10"/>
