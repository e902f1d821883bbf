<?xml version="1.0" encoding="UTF-8"?>
<!-- The .keyswarm document type, so file managers open documents with Keyswarm.
     A .keyswarm file is JSON whose top-level object has "format": "keyswarm" (core/document). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-keyswarm">
    <comment>Keyswarm particle scene</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.keyswarm"/>
    <!-- Without the extension: the format marker, written indented (QJsonDocument::Indented, one
         space after the colon) or compact. The writer sorts keys, so "export" and "forces" come
         before it: look through the first 16 KiB (what Qt's QMimeDatabase reads). -->
    <magic priority="80">
      <match type="string" offset="0:16384" value="&quot;format&quot;: &quot;keyswarm&quot;"/>
      <match type="string" offset="0:16384" value="&quot;format&quot;:&quot;keyswarm&quot;"/>
    </magic>
  </mime-type>
</mime-info>
