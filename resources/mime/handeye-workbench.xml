<?xml version="1.0" encoding="UTF-8"?>
<!-- The workbench's session file (core/session/SessionJson.cpp, README "Session file"), a JSON
     document whose top-level "format" is "handeye-workbench-session". Installed into
     share/mime/packages/; file managers then open sessions with the workbench, not with a
     JSON editor, and the .desktop entry and the AppStream metainfo name this type. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-handeye-workbench-session">
    <comment>HandEye Workbench session</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="text-x-generic"/>
    <!-- The GUI and the commands write session.json: a literal name, matched before the
         *.json of application/json. -->
    <glob pattern="session.json" weight="60"/>
    <!-- By content where the name says nothing (no glob matches, or a program sniffs the
         data); another *.json name stays application/json, as shared-mime-info takes a
         single glob match without reading the file. The keys are written sorted, so
         "format" follows "camera" (a few hundred bytes): 4 KiB suffice. -->
    <magic priority="60">
      <match type="string" value="&quot;format&quot;: &quot;handeye-workbench-session&quot;" offset="0:4096"/>
    </magic>
  </mime-type>
</mime-info>
