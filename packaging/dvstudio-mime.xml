<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-dvstudio-project">
    <comment>DV Studio project</comment>
    <comment xml:lang="de">DV-Studio-Projekt</comment>
    <sub-class-of type="application/vnd.sqlite3"/>
    <generic-icon name="application-x-dvstudio-project"/>
    <glob pattern="*.dvproj"/>
    <!-- An SQLite file whose application_id (offset 68, big-endian) is 'DVSP'. -->
    <magic priority="60">
      <match type="string" offset="0" value="SQLite format 3">
        <match type="big32" offset="68" value="0x44565350"/>
      </match>
    </magic>
  </mime-type>
</mime-info>
