<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.adit.Studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>Adit Studio</name>
  <summary>Commissioning and mapping workstation for underground mines</summary>
  <description>
    <p>
      Adit Studio is the workstation engineers use to commission autonomous vehicles in
      underground mines. It loads sensor logs recorded on LHD loaders, trucks and
      inspection drones, runs the engine's steps on them, and shows the results.
    </p>
    <ul>
      <li>Commissioning projects that record every run with its parameters</li>
      <li>3D view of point-cloud maps coloured by height or intensity, with trajectories</li>
      <li>Grid map view with layers, map comparison and measuring</li>
      <li>Jobs with progress, time estimates and clean cancel</li>
    </ul>
  </description>
  <launchable type="desktop-id">adit-studio.desktop</launchable>
  <provides>
    <binary>adit-studio</binary>
    <binary>adit</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <url type="homepage">https://github.com/adit/adit</url>
  <developer_name>The Adit developers</developer_name>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-01-12">
      <description>
        <p>First workstation release: projects, 3D view, grid map view and jobs.</p>
      </description>
    </release>
  </releases>
</component>
