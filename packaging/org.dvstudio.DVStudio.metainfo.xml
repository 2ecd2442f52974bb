<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.dvstudio.DVStudio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>DV Studio</name>
  <summary>Learn dynamic visemes from speech video and animate speech</summary>
  <summary xml:lang="de">Dynamische Viseme aus Sprechvideos lernen und Sprechen animieren</summary>
  <description>
    <p>
      DV Studio turns phonetically labelled speech video into dynamic visemes, the units
      of visual speech described by Taylor, Mahler, Theobald and Matthews in "Dynamic
      Units of Visual Speech" (SCA 2012), and turns new speech into animation for any
      character.
    </p>
    <p xml:lang="de">
      DV Studio macht aus phonetisch annotierten Sprechvideos dynamische Viseme, die
      Einheiten sichtbarer Sprache aus „Dynamic Units of Visual Speech“ von Taylor,
      Mahler, Theobald und Matthews (SCA 2012), und aus neuer Sprache Animation für
      beliebige Figuren.
    </p>
    <p>Features:</p>
    <p xml:lang="de">Funktionen:</p>
    <ul>
      <li>Projects in a single file that refers to the media by relative paths</li>
      <li xml:lang="de">Projekte in einer einzigen Datei, die die Medien über relative Pfade findet</li>
      <li>Praat TextGrid, TIMIT, HTK, Festival, GRID and ELAN labels</li>
      <li xml:lang="de">Etiketten aus Praat-TextGrid, TIMIT, HTK, Festival, GRID und ELAN</li>
      <li>A frame-accurate labelling editor with waveform and audio playback</li>
      <li xml:lang="de">Ein bildgenauer Etikettier-Editor mit Wellenform und Tonwiedergabe</li>
      <li>The dvtool command line for pipelines</li>
      <li xml:lang="de">Die Kommandozeile dvtool für Pipelines</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.dvstudio.DVStudio.desktop</launchable>
  <url type="homepage">https://dvstudio.invalid</url>
  <developer_name>DV Studio developers</developer_name>
  <provides>
    <binary>dvstudio</binary>
    <binary>dvtool</binary>
    <mediatype>application/x-dvstudio-project</mediatype>
  </provides>
  <categories>
    <category>Graphics</category>
    <category>3DGraphics</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-12">
      <description>
        <p>First release: projects, label formats, the corpus and labelling editors, dvtool.</p>
      </description>
    </release>
  </releases>
</component>
