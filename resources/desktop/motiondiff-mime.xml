<?xml version="1.0" encoding="UTF-8"?>
<!-- The file types MotionDiff opens, so a double click on one starts it
     (resources/desktop/motiondiff.desktop lists the same types). The capture
     formats have no freedesktop.org type yet; these names follow its x- rule. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-c3d">
    <comment>C3D motion capture</comment>
    <generic-icon name="x-office-document"/>
    <glob pattern="*.c3d"/>
  </mime-type>
  <mime-type type="application/x-trc">
    <comment>TRC marker trajectories</comment>
    <sub-class-of type="text/plain"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.trc"/>
    <magic priority="60">
      <match type="string" value="PathFileType" offset="0"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-bvh">
    <comment>BVH motion capture</comment>
    <sub-class-of type="text/plain"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.bvh"/>
    <magic priority="60">
      <match type="string" value="HIERARCHY" offset="0"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-motiondiff-project">
    <comment>MotionDiff project</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="x-office-document"/>
    <glob pattern="*.motiondiff"/>
    <magic priority="60">
      <match type="string" value="&quot;motiondiff-project&quot;" offset="0:256"/>
    </magic>
  </mime-type>
</mime-info>
