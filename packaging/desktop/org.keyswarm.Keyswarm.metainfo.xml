<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata: what software centres show for Keyswarm. Validated by tests/packaging. -->
<component type="desktop-application">
  <id>org.keyswarm.Keyswarm</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>Keyswarm</name>
  <summary>Keyframe particle effects that form letters and shapes</summary>
  <developer_name>The Keyswarm developers</developer_name>
  <description>
    <p>
      Keyswarm is an authoring tool for keyframed particle effects: smoke that forms letters,
      sand that becomes a shape, an image that dissolves and reforms. Particles move under real
      physics (gravity, wind, drag, turbulence, vortices) and still arrive exactly on the targets
      you keyframe, following Dingle and Keyser, "Keyframing Particles of Physically Based
      Systems" (2005).
    </p>
    <p>Features:</p>
    <ul>
      <li>Targets from drawn polygons, text in any installed font, SVG files and images</li>
      <li>Position, density and boundary keyframes on a timeline, with hold and release</li>
      <li>A live viewport with instant scrubbing</li>
      <li>Export to PNG sequences with alpha, PLY particle caches and preview videos</li>
      <li>A headless command line for render machines, with the same bytes on every run</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.keyswarm.Keyswarm.desktop</launchable>
  <icon type="stock">org.keyswarm.Keyswarm</icon>
  <url type="homepage">https://keyswarm.invalid</url>
  <categories>
    <category>Graphics</category>
    <category>3DGraphics</category>
  </categories>
  <keywords>
    <keyword>particles</keyword>
    <keyword>smoke</keyword>
    <keyword>keyframe</keyword>
    <keyword>animation</keyword>
  </keywords>
  <provides>
    <binary>keyswarm</binary>
    <mediatype>application/x-keyswarm</mediatype>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-15">
      <description>
        <p>First release: the editor, the command line and the Debian package.</p>
      </description>
    </release>
  </releases>
</component>
