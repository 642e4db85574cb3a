<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.sitewalk.SiteWalk</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>SiteWalk</name>
  <summary>Construction-site safety inspection with a quadruped robot</summary>
  <summary xml:lang="es">Inspección de seguridad en obra con un robot cuadrúpedo</summary>
  <description>
    <p>
      SiteWalk is the operator console a safety inspector runs on a field laptop beside a
      Unitree Go2 robot. The robot maps the site with its LiDAR and walks a route while its
      camera frames are checked, one by one, against OSHA 29 CFR 1926 by vision and language
      models that run on the laptop itself.
    </p>
    <p>Features:</p>
    <ul>
      <li>A 3D map of the site with the robot, its path and every finding</li>
      <li>A safe/unsafe verdict for every frame, on a timeline</li>
      <li>A report whose every line traces back to the rule, the regulation, the caption and the frame</li>
      <li>Review, editing and export to PDF, HTML, Markdown, CSV and JSON</li>
      <li>A simulated robot and sites, so everything works without hardware</li>
    </ul>
    <p>Frames and findings never leave the site: all models run through a local Ollama server.</p>
  </description>
  <launchable type="desktop-id">org.sitewalk.SiteWalk.desktop</launchable>
  <url type="homepage">https://sitewalk.example.org/</url>
  <developer_name>The SiteWalk developers</developer_name>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <keywords>
    <keyword>safety</keyword>
    <keyword>construction</keyword>
    <keyword>inspection</keyword>
    <keyword>robot</keyword>
  </keywords>
  <provides>
    <binary>sitewalk</binary>
    <binary>sitewalk-cli</binary>
  </provides>
  <requires>
    <display_length compare="ge">768</display_length>
  </requires>
  <supports>
    <control>pointing</control>
    <control>keyboard</control>
    <control>touch</control>
  </supports>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First release: simulator, Go2 link, SLAM, navigation, the four AI stages, review and export.</p>
      </description>
    </release>
  </releases>
</component>
