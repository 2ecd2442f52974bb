<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>QProgressDialog</name>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
</context>
<context>
    <name>dv::AddBoundary</name>
    <message>
        <source>Add Boundary</source>
        <translation>Grenze hinzufügen</translation>
    </message>
</context>
<context>
    <name>dv::AnimateCommands</name>
    <message>
        <source>Animate &quot;%1&quot;</source>
        <translation>„%1“ animieren</translation>
    </message>
    <message>
        <source>Force %1 on %2</source>
        <translation>%1 auf %2 erzwingen</translation>
    </message>
    <message>
        <source>Release the Viseme on %1</source>
        <translation>Visem auf %1 freigeben</translation>
    </message>
    <message>
        <source>Set the Weight %1 to %2</source>
        <translation>Gewicht %1 auf %2 setzen</translation>
    </message>
    <message>
        <source>Reset the Weights to the Paper&apos;s</source>
        <translation>Gewichte auf die des Artikels zurücksetzen</translation>
    </message>
</context>
<context>
    <name>dv::AnimateEditor</name>
    <message>
        <source>Animate</source>
        <translation>Animation</translation>
    </message>
    <message>
        <source>&amp;Speak</source>
        <translation>&amp;Sprechen</translation>
    </message>
    <message>
        <source>Open &amp;Label File...</source>
        <translation>&amp;Label-Datei öffnen...</translation>
    </message>
    <message>
        <source>Dynamic visemes</source>
        <translation>Dynamische Viseme</translation>
    </message>
    <message>
        <source>Static visemes (baseline)</source>
        <translation>Statische Viseme (Vergleich)</translation>
    </message>
    <message>
        <source>Tracked (ground truth)</source>
        <translation>Verfolgt (Referenz)</translation>
    </message>
    <message>
        <source>Previous Frame</source>
        <translation>Vorheriges Bild</translation>
    </message>
    <message>
        <source>Play / Pause</source>
        <translation>Abspielen / Pause</translation>
    </message>
    <message>
        <source>Next Frame</source>
        <translation>Nächstes Bild</translation>
    </message>
    <message>
        <source>Zoom In</source>
        <translation>Vergrößern</translation>
    </message>
    <message>
        <source>Zoom Out</source>
        <translation>Verkleinern</translation>
    </message>
    <message>
        <source>Show All</source>
        <translation>Alles zeigen</translation>
    </message>
    <message>
        <source>Type a sentence to animate</source>
        <translation>Einen Satz zum Animieren eingeben</translation>
    </message>
    <message>
        <source>Speak the sentence with Festival and animate its phones</source>
        <translation>Den Satz mit Festival sprechen und seine Phone animieren</translation>
    </message>
    <message>
        <source>Open Label File</source>
        <translation>Label-Datei öffnen</translation>
    </message>
    <message>
        <source>Label files (*.TextGrid *.textgrid *.lab *.phn *.align *.json);;All files (*)</source>
        <translation>Label-Dateien (*.TextGrid *.textgrid *.lab *.phn *.align *.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>A corpus sentence: animated from its phones and shown against its tracked face</source>
        <translation>Ein Korpussatz: aus seinen Phonen animiert und neben seinem verfolgten Gesicht gezeigt</translation>
    </message>
    <message>
        <source>Corpus sentence:</source>
        <translation>Korpussatz:</translation>
    </message>
    <message>
        <source>Figure 14: component of c</source>
        <translation>Abbildung 14: Komponente von c</translation>
    </message>
    <message>
        <source>The appearance-model parameter plotted against time</source>
        <translation>Der Parameter des Erscheinungsmodells über der Zeit</translation>
    </message>
    <message>
        <source>No project is open.</source>
        <translation>Kein Projekt ist geöffnet.</translation>
    </message>
    <message>
        <source>Reading the viseme model...</source>
        <translation>Visemmodell wird gelesen...</translation>
    </message>
    <message>
        <source>Reading the viseme model was cancelled.</source>
        <translation>Das Lesen des Visemmodells wurde abgebrochen.</translation>
    </message>
    <message>
        <source>This project cannot be animated yet: %1</source>
        <translation>Dieses Projekt kann noch nicht animiert werden: %1</translation>
    </message>
    <message numerus="yes">
        <source>Viseme model version %1: %n viseme(s). Type a sentence, open a label file or choose a corpus sentence.</source>
        <translation>
            <numerusform>Visemmodell-Version %1: %n Visem. Einen Satz eingeben, eine Label-Datei öffnen oder einen Korpussatz wählen.</numerusform>
            <numerusform>Visemmodell-Version %1: %n Viseme. Einen Satz eingeben, eine Label-Datei öffnen oder einen Korpussatz wählen.</numerusform>
        </translation>
    </message>
    <message>
        <source>(choose one)</source>
        <translation>(bitte wählen)</translation>
    </message>
    <message>
        <source>%1 (held out)</source>
        <translation>%1 (zurückgehalten)</translation>
    </message>
    <message>
        <source>Type a sentence first.</source>
        <translation>Zuerst einen Satz eingeben.</translation>
    </message>
    <message>
        <source>No folder for the spoken audio: %1</source>
        <translation>Kein Ordner für die gesprochene Tonspur: %1</translation>
    </message>
    <message>
        <source>Speaking with Festival...</source>
        <translation>Festival spricht...</translation>
    </message>
    <message>
        <source>Speaking was cancelled.</source>
        <translation>Das Sprechen wurde abgebrochen.</translation>
    </message>
    <message>
        <source>The sentence cannot be spoken: %1 (a label file or a corpus sentence can still be animated)</source>
        <translation>Der Satz kann nicht gesprochen werden: %1 (eine Label-Datei oder ein Korpussatz lässt sich trotzdem animieren)</translation>
    </message>
    <message>
        <source>Force a viseme on %1</source>
        <translation>Ein Visem auf %1 erzwingen</translation>
    </message>
    <message>
        <source>%1 — sequence cost %2</source>
        <translation>%1 — Kosten der Folge %2</translation>
    </message>
    <message>
        <source>The best sequence with %1 on %2 costs %3 (eq 7)</source>
        <translation>Die beste Folge mit %1 auf %2 kostet %3 (Gl. 7)</translation>
    </message>
    <message>
        <source>No viseme covers these phones</source>
        <translation>Kein Visem deckt diese Phone ab</translation>
    </message>
    <message>
        <source>Release the Forced Viseme</source>
        <translation>Erzwungenes Visem freigeben</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; on %2, %3–%4 s</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; auf %2, %3–%4 s</translation>
    </message>
    <message>
        <source> (forced)</source>
        <translation> (erzwungen)</translation>
    </message>
    <message>
        <source> (phones only contained in a member&apos;s string)</source>
        <translation> (Phone nur in der Phonfolge eines Mitglieds enthalten)</translation>
    </message>
    <message>
        <source>log Pr(phones | v), eq 8</source>
        <translation>log Pr(Phone | v), Gl. 8</translation>
    </message>
    <message>
        <source>log Pr(v | previous)</source>
        <translation>log Pr(v | vorheriges)</translation>
    </message>
    <message>
        <source>duration |ln(span / mean)|</source>
        <translation>Dauer |ln(Spanne / Mittel)|</translation>
    </message>
    <message>
        <source>discontinuity d</source>
        <translation>Unstetigkeit d</translation>
    </message>
    <message>
        <source>this unit&apos;s weighted cost</source>
        <translation>gewichtete Kosten dieser Einheit</translation>
    </message>
    <message>
        <source>Sequence total %1 (−log Pr %2, t&lt;sub&gt;s&lt;/sub&gt; %3, d %4)</source>
        <translation>Summe der Folge %1 (−log Pr %2, t&lt;sub&gt;s&lt;/sub&gt; %3, d %4)</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;Runners-up&lt;/b&gt;</source>
        <translation>&lt;br&gt;&lt;b&gt;Nächstbeste&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;br&gt;%1. total %2 (+%3): %4</source>
        <translation>&lt;br&gt;%1. Summe %2 (+%3): %4</translation>
    </message>
    <message>
        <source>No animation: %1</source>
        <translation>Keine Animation: %1</translation>
    </message>
    <message>
        <source>Type a sentence, open a label file or choose a corpus sentence</source>
        <translation>Einen Satz eingeben, eine Label-Datei öffnen oder einen Korpussatz wählen</translation>
    </message>
    <message>
        <source>Nothing to animate yet.</source>
        <translation>Noch nichts zu animieren.</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n viseme(s), cost %2; bilabial closure %3 of %4 (dynamic), %5 of %6 (static)</source>
        <translation>
            <numerusform>%1: %n Visem, Kosten %2; bilabialer Verschluss %3 von %4 (dynamisch), %5 von %6 (statisch)</numerusform>
            <numerusform>%1: %n Viseme, Kosten %2; bilabialer Verschluss %3 von %4 (dynamisch), %5 von %6 (statisch)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>; %n forced</source>
        <translation>
            <numerusform>; %n erzwungen</numerusform>
            <numerusform>; %n erzwungen</numerusform>
        </translation>
    </message>
    <message>
        <source>Hover a viseme for its costs; right-click a viseme or a span of phones to force another.</source>
        <translation>Zeiger auf ein Visem zeigt seine Kosten; Rechtsklick auf ein Visem oder eine Phonspanne erzwingt ein anderes.</translation>
    </message>
    <message>
        <source>frame %1, %2 s</source>
        <translation>Bild %1, %2 s</translation>
    </message>
    <message>
        <source>%1 (flagged)</source>
        <translation>%1 (markiert)</translation>
    </message>
    <message>
        <source>The track ends at frame %1.</source>
        <translation>Die Spur endet bei Bild %1.</translation>
    </message>
    <message>
        <source>tracked</source>
        <translation>verfolgt</translation>
    </message>
    <message>
        <source>dynamic</source>
        <translation>dynamisch</translation>
    </message>
    <message>
        <source>static</source>
        <translation>statisch</translation>
    </message>
    <message>
        <source>; RMS error against tracked: %1 (dynamic), %2 (static)</source>
        <translation>; RMS-Fehler gegenüber dem verfolgten Gesicht: %1 (dynamisch), %2 (statisch)</translation>
    </message>
    <message>
        <source>Paper&apos;s Defaults</source>
        <translation>Werte des Artikels</translation>
    </message>
    <message>
        <source>Weights of eq 7:</source>
        <translation>Gewichte von Gl. 7:</translation>
    </message>
    <message>
        <source>α (alpha): the weight of −log Pr(V|P), eq 8: how unlikely the visemes are for these phones and after each other</source>
        <translation>α (Alpha): das Gewicht von −log Pr(V|P), Gl. 8: wie unwahrscheinlich die Viseme für diese Phone und nacheinander sind</translation>
    </message>
    <message>
        <source>β (beta): the weight of the duration mismatch t&lt;sub&gt;s&lt;/sub&gt;: how far each viseme must be stretched or squeezed from its mean duration</source>
        <translation>β (Beta): das Gewicht der Dauerabweichung t&lt;sub&gt;s&lt;/sub&gt;: wie stark jedes Visem gegenüber seiner mittleren Dauer gedehnt oder gestaucht werden muss</translation>
    </message>
    <message>
        <source>γ (gamma): the weight of the discontinuity d: the jumps in c between one viseme&apos;s end and the next one&apos;s start</source>
        <translation>γ (Gamma): das Gewicht der Unstetigkeit d: die Sprünge in c zwischen dem Ende eines Visems und dem Anfang des nächsten</translation>
    </message>
    <message>
        <source>Back-off</source>
        <translation>Rückfall</translation>
    </message>
    <message>
        <source>The back-off&apos;s discount for phone strings only contained in a member&apos;s string (not seen exactly with the viseme); 0 uses exact strings only</source>
        <translation>Der Abschlag des Rückfalls für Phonfolgen, die nur in der Phonfolge eines Mitglieds enthalten sind (nicht genau so mit dem Visem gesehen); 0 verwendet nur genaue Folgen</translation>
    </message>
    <message>
        <source>The paper&apos;s weights: α 0.699, β 0.3, γ 0.001, back-off 0.1</source>
        <translation>Die Gewichte des Artikels: α 0,699, β 0,3, γ 0,001, Rückfall 0,1</translation>
    </message>
</context>
<context>
    <name>dv::AnimateTimeline</name>
    <message>
        <source>visemes</source>
        <translation>Viseme</translation>
    </message>
    <message>
        <source>dynamic, eq 7</source>
        <translation>dynamisch, Gl. 7</translation>
    </message>
    <message>
        <source>%1 (forced)</source>
        <translation>%1 (erzwungen)</translation>
    </message>
</context>
<context>
    <name>dv::ClusterVisemes</name>
    <message numerus="yes">
        <source>Cluster into %n Visemes</source>
        <translation>
            <numerusform>In %n Visem gruppieren</numerusform>
            <numerusform>In %n Viseme gruppieren</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>dv::CorpusEditor</name>
    <message>
        <source>Corpus</source>
        <translation>Korpus</translation>
    </message>
    <message>
        <source>&amp;Import...</source>
        <translation>&amp;Importieren …</translation>
    </message>
    <message>
        <source>Import videos, audio and label files into the project</source>
        <translation>Videos, Audio- und Etikettendateien in das Projekt importieren</translation>
    </message>
    <message>
        <source>&amp;Label Utterance</source>
        <translation>Äußerung &amp;etikettieren</translation>
    </message>
    <message>
        <source>Open the selected utterance in the labelling editor</source>
        <translation>Die ausgewählte Äußerung im Etikettier-Editor öffnen</translation>
    </message>
    <message>
        <source>No project is open. Use File &gt; New or File &gt; Open.</source>
        <translation>Kein Projekt geöffnet. Verwenden Sie Datei &gt; Neues Projekt oder Datei &gt; Projekt öffnen.</translation>
    </message>
    <message numerus="yes">
        <source>%n utterance(s), %1 s, %2 phones</source>
        <translation>
            <numerusform>%n Äußerung, %1 s, %2 Laute</numerusform>
            <numerusform>%n Äußerungen, %1 s, %2 Laute</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n synthetic (made by the sample-corpus generator)</source>
        <translation>
            <numerusform>davon %n synthetisch (vom Beispielkorpus-Generator erzeugt)</numerusform>
            <numerusform>davon %n synthetisch (vom Beispielkorpus-Generator erzeugt)</numerusform>
        </translation>
    </message>
    <message>
        <source>The project is empty. Import videos and label files with Import (Ctrl+I).</source>
        <translation>Das Projekt ist leer. Importieren Sie Videos und Etikettendateien mit Importieren (Strg+I).</translation>
    </message>
</context>
<context>
    <name>dv::CurveCommands</name>
    <message numerus="yes">
        <source>Move %n Key(s)</source>
        <translation>
            <numerusform>%n Key verschieben</numerusform>
            <numerusform>%n Keys verschieben</numerusform>
        </translation>
    </message>
    <message>
        <source>Move a Tangent</source>
        <translation>Tangente verschieben</translation>
    </message>
    <message>
        <source>Set In Tangents to %1</source>
        <translation>Eingangstangenten auf %1 setzen</translation>
    </message>
    <message>
        <source>Set Out Tangents to %1</source>
        <translation>Ausgangstangenten auf %1 setzen</translation>
    </message>
    <message>
        <source>Set Tangents to %1</source>
        <translation>Tangenten auf %1 setzen</translation>
    </message>
    <message>
        <source>Unify Tangents</source>
        <translation>Tangenten vereinheitlichen</translation>
    </message>
    <message>
        <source>Insert a Key</source>
        <translation>Key setzen</translation>
    </message>
    <message numerus="yes">
        <source>Delete %n Key(s)</source>
        <translation>
            <numerusform>%n Key löschen</numerusform>
            <numerusform>%n Keys löschen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Paste %n Key(s)</source>
        <translation>
            <numerusform>%n Key einfügen</numerusform>
            <numerusform>%n Keys einfügen</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>dv::CurveExportIO</name>
    <message>
        <source>%1: no curve exporter writes this kind of file (is its plugin installed?)</source>
        <translation>%1: kein Kurvenexporter schreibt diese Art von Datei (ist das passende Plugin installiert?)</translation>
    </message>
    <message>
        <source>no curve format &quot;%1&quot; (is its plugin installed?)</source>
        <translation>kein Kurvenformat »%1« (ist sein Plugin installiert?)</translation>
    </message>
    <message>
        <source>%1: the %2 format needs the rig</source>
        <translation>%1: das Format %2 benötigt das Rig</translation>
    </message>
</context>
<context>
    <name>dv::CurveGraph</name>
    <message>
        <source>Spline</source>
        <translation>Spline</translation>
    </message>
    <message>
        <source>Linear</source>
        <translation>Linear</translation>
    </message>
    <message>
        <source>Clamped</source>
        <translation>Begrenzt</translation>
    </message>
    <message>
        <source>Plateau</source>
        <translation>Plateau</translation>
    </message>
    <message>
        <source>Flat</source>
        <translation>Flach</translation>
    </message>
    <message>
        <source>Stepped</source>
        <translation>Stufe</translation>
    </message>
    <message>
        <source>Stepped Next</source>
        <translation>Stufe (nächster Key)</translation>
    </message>
    <message>
        <source>Fixed</source>
        <translation>Fest</translation>
    </message>
    <message>
        <source>Frame All</source>
        <translation>Alles einpassen</translation>
    </message>
    <message>
        <source>Frame Selection</source>
        <translation>Auswahl einpassen</translation>
    </message>
    <message>
        <source>Snap to Frames</source>
        <translation>An Bildern einrasten</translation>
    </message>
    <message>
        <source>Keys land on whole frames while dragged (hold Ctrl to place them freely)</source>
        <translation>Keys rasten beim Ziehen auf ganzen Bildern ein (Strg gedrückt halten, um sie frei zu platzieren)</translation>
    </message>
    <message>
        <source>Insert Key</source>
        <translation>Key setzen</translation>
    </message>
    <message>
        <source>Delete Keys</source>
        <translation>Keys löschen</translation>
    </message>
    <message>
        <source>Copy Keys</source>
        <translation>Keys kopieren</translation>
    </message>
    <message>
        <source>Paste Keys</source>
        <translation>Keys einfügen</translation>
    </message>
    <message>
        <source>Select All Keys</source>
        <translation>Alle Keys auswählen</translation>
    </message>
    <message>
        <source>Unify Tangents</source>
        <translation>Tangenten vereinheitlichen</translation>
    </message>
    <message>
        <source>Set the selected keys&apos; tangents to %1</source>
        <translation>Die Tangenten der ausgewählten Keys auf %1 setzen</translation>
    </message>
    <message numerus="yes">
        <source>Copied %n key(s)</source>
        <translation>
            <numerusform>%n Key kopiert</numerusform>
            <numerusform>%n Keys kopiert</numerusform>
        </translation>
    </message>
    <message>
        <source>There are no copied keys to paste</source>
        <translation>Es gibt keine kopierten Keys zum Einfügen</translation>
    </message>
    <message>
        <source>None of the copied keys&apos; controls is in these curves</source>
        <translation>Keiner der Regler der kopierten Keys ist unter diesen Kurven</translation>
    </message>
    <message>
        <source>Tangents</source>
        <translation>Tangenten</translation>
    </message>
    <message>
        <source>In Tangents</source>
        <translation>Eingangstangenten</translation>
    </message>
    <message>
        <source>Out Tangents</source>
        <translation>Ausgangstangenten</translation>
    </message>
    <message>
        <source>Insert Key Here</source>
        <translation>Key hier setzen</translation>
    </message>
    <message>
        <source>No curves</source>
        <translation>Keine Kurven</translation>
    </message>
    <message>
        <source>frame (%1)</source>
        <translation>Bild (%1)</translation>
    </message>
</context>
<context>
    <name>dv::CurveTablePlugin</name>
    <message>
        <source>Curve table (JSON or CSV)</source>
        <translation>Kurventabelle (JSON oder CSV)</translation>
    </message>
    <message>
        <source>the sampling rate; default the rig&apos;s</source>
        <translation>die Abtastrate; Standard: die des Rigs</translation>
    </message>
    <message>
        <source>what a CSV file holds: the samples, or the keys as they are</source>
        <translation>was eine CSV-Datei enthält: die Abtastwerte oder die Keys, wie sie sind</translation>
    </message>
    <message>
        <source>%1: the curve-table exporter has no option &quot;%2&quot; (it has fps and csv)</source>
        <translation>%1: der Kurventabellen-Exporter hat keine Option »%2« (er hat fps und csv)</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a value of the option %3</source>
        <translation>%1: »%2« ist kein Wert der Option %3</translation>
    </message>
</context>
<context>
    <name>dv::ElanPlugin</name>
    <message>
        <source>not well-formed XML: %1</source>
        <translation>kein wohlgeformtes XML: %1</translation>
    </message>
    <message>
        <source>the file is empty</source>
        <translation>die Datei ist leer</translation>
    </message>
    <message>
        <source>not an ELAN document: the root element is &lt;%1&gt;, not &lt;ANNOTATION_DOCUMENT&gt;</source>
        <translation>kein ELAN-Dokument: Das Wurzelelement ist &lt;%1&gt;, nicht &lt;ANNOTATION_DOCUMENT&gt;</translation>
    </message>
    <message>
        <source>time units &quot;%1&quot; are not supported (only milliseconds)</source>
        <translation>Zeiteinheiten »%1« werden nicht unterstützt (nur Millisekunden)</translation>
    </message>
    <message>
        <source>a TIME_SLOT without TIME_SLOT_ID</source>
        <translation>ein TIME_SLOT ohne TIME_SLOT_ID</translation>
    </message>
    <message>
        <source>TIME_VALUE &quot;%1&quot; of time slot %2 is not a whole number of milliseconds</source>
        <translation>TIME_VALUE »%1« des Zeitslots %2 ist keine ganze Zahl von Millisekunden</translation>
    </message>
    <message>
        <source>a TIER without TIER_ID</source>
        <translation>ein TIER ohne TIER_ID</translation>
    </message>
    <message>
        <source>annotation %1 lacks TIME_SLOT_REF1 or TIME_SLOT_REF2</source>
        <translation>bei Annotation %1 fehlt TIME_SLOT_REF1 oder TIME_SLOT_REF2</translation>
    </message>
    <message>
        <source>reference annotation %1 lacks ANNOTATION_REF</source>
        <translation>bei Referenzannotation %1 fehlt ANNOTATION_REF</translation>
    </message>
    <message>
        <source>reference to annotation %1, which does not exist</source>
        <translation>Verweis auf Annotation %1, die nicht existiert</translation>
    </message>
    <message>
        <source>annotation %1 refers to time slot %2, which does not exist</source>
        <translation>Annotation %1 verweist auf Zeitslot %2, der nicht existiert</translation>
    </message>
    <message>
        <source>ELAN annotation document</source>
        <translation>ELAN-Annotationsdokument</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1: Datei nicht vorhanden</translation>
    </message>
    <message>
        <source>%1: cannot be opened: %2</source>
        <translation>%1: kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>%1: cannot be written: %2</source>
        <translation>%1: kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>annotation references nest more than 64 deep or form a cycle at %1</source>
        <translation>Annotationsverweise sind tiefer als 64 verschachtelt oder bilden bei %1 einen Zyklus</translation>
    </message>
    <message>
        <source>annotation %1 on tier &quot;%2&quot; ends (%3 ms) before or where it starts (%4 ms); it is left out</source>
        <translation>Annotation %1 auf Ebene »%2« endet (%3 ms) vor oder an ihrem Beginn (%4 ms); sie wird ausgelassen</translation>
    </message>
    <message>
        <source>annotation %1 on tier &quot;%2&quot; starts (%3 ms) before the one before it ends (%4 ms); it is left out</source>
        <translation>Annotation %1 auf Ebene »%2« beginnt (%3 ms), bevor die vorherige endet (%4 ms); sie wird ausgelassen</translation>
    </message>
</context>
<context>
    <name>dv::GestureTierTool</name>
    <message>
        <source>The gestures tier is read-only: gestures come from segmentation, and each one&apos;s label is the phones it overlaps.</source>
        <translation>Die Gestenebene ist schreibgeschützt: Gesten stammen aus der Segmentierung, und jede ist mit den Lauten beschriftet, die sie überlappt.</translation>
    </message>
    <message>
        <source>Gesture boundaries cannot be moved: gestures come from segmentation. Cut the gestures again (dvtool segment) to change them.</source>
        <translation>Gestengrenzen lassen sich nicht verschieben: Gesten stammen aus der Segmentierung. Schneiden Sie die Gesten neu (dvtool segment), um sie zu ändern.</translation>
    </message>
</context>
<context>
    <name>dv::GltfAnimPlugin</name>
    <message>
        <source>glTF morph-weight animation</source>
        <translation>glTF-Animation der Morph-Gewichte</translation>
    </message>
    <message>
        <source>copy: the animation added to a copy of the rig&apos;s own file; new: a new file holding the rig&apos;s mesh (the default for a rig that has no file, such as the sample rig)</source>
        <translation>copy: die Animation wird einer Kopie der eigenen Datei des Rigs hinzugefügt; new: eine neue Datei mit dem Netz des Rigs (Standard für ein Rig ohne Datei, etwa das Beispiel-Rig)</translation>
    </message>
    <message>
        <source>auto: STEP when every key is a step, else CUBICSPLINE (exact); linear: sampled (Blender reads this one exactly at the frames)</source>
        <translation>auto: STEP, wenn jeder Key eine Stufe ist, sonst CUBICSPLINE (exakt); linear: abgetastet (Blender liest diese Variante an den Bildern exakt)</translation>
    </message>
    <message>
        <source>the sampling rate for linear (and for step keys among cubic ones); default the rig&apos;s</source>
        <translation>die Abtastrate für linear (und für Stufen-Keys zwischen kubischen); Standard: die des Rigs</translation>
    </message>
    <message>
        <source>keep the animations already in the rig&apos;s file (copy mode)</source>
        <translation>die bereits in der Datei des Rigs vorhandenen Animationen behalten (Modus copy)</translation>
    </message>
    <message>
        <source>%1: a glTF export needs the rig</source>
        <translation>%1: ein glTF-Export benötigt das Rig</translation>
    </message>
    <message>
        <source>%1: the glTF exporter has no option &quot;%2&quot; (it has mode, interpolation, fps and keepAnimations)</source>
        <translation>%1: der glTF-Exporter hat keine Option »%2« (er hat mode, interpolation, fps und keepAnimations)</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a value of the option %3</source>
        <translation>%1: »%2« ist kein Wert der Option %3</translation>
    </message>
    <message>
        <source>curves that drive no morph target: %1</source>
        <translation>Kurven, die kein Morph-Target steuern: %1</translation>
    </message>
</context>
<context>
    <name>dv::GraphEditor</name>
    <message>
        <source>Tick a control to show its curve</source>
        <translation>Einen Regler ankreuzen, um seine Kurve zu zeigen</translation>
    </message>
    <message>
        <source>Click a key to select it, drag across empty space to select several, Ctrl+click to insert one</source>
        <translation>Einen Key anklicken, um ihn auszuwählen; über leere Fläche ziehen, um mehrere auszuwählen; Strg+Klick setzt einen neuen</translation>
    </message>
    <message numerus="yes">
        <source>%n key(s) selected</source>
        <translation>
            <numerusform>%n Key ausgewählt</numerusform>
            <numerusform>%n Keys ausgewählt</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: frame %2 (%3 s), value %4; tangents in %5, out %6</source>
        <translation>%1: Bild %2 (%3 s), Wert %4; Tangenten: Eingang %5, Ausgang %6</translation>
    </message>
</context>
<context>
    <name>dv::ImportDialog</name>
    <message>
        <source>Replace utterances that are already in the project</source>
        <translation>Äußerungen ersetzen, die bereits im Projekt sind</translation>
    </message>
    <message>
        <source>Skip videos that have no label file</source>
        <translation>Videos ohne Etikettendatei überspringen</translation>
    </message>
    <message>
        <source>Import into %1</source>
        <translation>In %1 importieren</translation>
    </message>
    <message>
        <source>Choose &amp;Folder...</source>
        <translation>&amp;Ordner wählen …</translation>
    </message>
    <message>
        <source>Choose F&amp;iles...</source>
        <translation>&amp;Dateien wählen …</translation>
    </message>
    <message>
        <source>Choose a folder to import every utterance in it (clip.mp4, clip.wav and clip.TextGrid make the utterance &quot;clip&quot;), or the files of one utterance: a video, an optional WAV or FLAC file, and label files.</source>
        <translation>Wählen Sie einen Ordner, um jede Äußerung darin zu importieren (clip.mp4, clip.wav und clip.TextGrid ergeben die Äußerung »clip«), oder die Dateien einer Äußerung: ein Video, optional eine WAV- oder FLAC-Datei sowie Etikettendateien.</translation>
    </message>
    <message>
        <source>Utterance</source>
        <translation>Äußerung</translation>
    </message>
    <message>
        <source>Video</source>
        <translation>Video</translation>
    </message>
    <message>
        <source>Audio</source>
        <translation>Audio</translation>
    </message>
    <message>
        <source>Labels</source>
        <translation>Etiketten</translation>
    </message>
    <message>
        <source>&amp;Import</source>
        <translation>&amp;Importieren</translation>
    </message>
    <message>
        <source>Import Folder</source>
        <translation>Ordner importieren</translation>
    </message>
    <message>
        <source>Videos, audio and labels (*.mp4 *.m4v *.mov *.avi *.mkv *.webm *.mpg *.mpeg *.wav *.flac *.TextGrid *.phn *.wrd *.lab *.mlf *.segs *.align *.txt);;</source>
        <translation>Videos, Audio und Etiketten (*.mp4 *.m4v *.mov *.avi *.mkv *.webm *.mpg *.mpeg *.wav *.flac *.TextGrid *.phn *.wrd *.lab *.mlf *.segs *.align *.txt);;</translation>
    </message>
    <message>
        <source>;;All files (*)</source>
        <translation>;;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Import Files of One Utterance</source>
        <translation>Dateien einer Äußerung importieren</translation>
    </message>
    <message numerus="yes">
        <source>%n tier(s) from a master label file</source>
        <translation>
            <numerusform>%n Ebene aus einer Master-Etikettendatei</numerusform>
            <numerusform>%n Ebenen aus einer Master-Etikettendatei</numerusform>
        </translation>
    </message>
    <message>
        <source>transcript %1</source>
        <translation>Transkript %1</translation>
    </message>
    <message>
        <source>(the video&apos;s own track)</source>
        <translation>(die Tonspur des Videos)</translation>
    </message>
    <message numerus="yes">
        <source>%n utterance(s) to import.</source>
        <translation>
            <numerusform>%n Äußerung zu importieren.</numerusform>
            <numerusform>%n Äußerungen zu importieren.</numerusform>
        </translation>
    </message>
    <message>
        <source>Importing...</source>
        <translation>Wird importiert …</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n utterance(s)</source>
        <translation>
            <numerusform>%n Äußerung importiert</numerusform>
            <numerusform>%n Äußerungen importiert</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, replaced %n</source>
        <translation>
            <numerusform>, %n ersetzt</numerusform>
            <numerusform>, %n ersetzt</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, skipped %n already in the project</source>
        <translation>
            <numerusform>, %n bereits im Projekt vorhandene übersprungen</numerusform>
            <numerusform>, %n bereits im Projekt vorhandene übersprungen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n failed</source>
        <translation>
            <numerusform>, %n fehlgeschlagen</numerusform>
            <numerusform>, %n fehlgeschlagen</numerusform>
        </translation>
    </message>
    <message>
        <source> (cancelled)</source>
        <translation> (abgebrochen)</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>Import</translation>
    </message>
</context>
<context>
    <name>dv::KneePlot</name>
    <message>
        <source>Click a k to cluster the gestures into that many visemes</source>
        <translation>Ein k anklicken, um die Gesten in so viele Viseme zu gruppieren</translation>
    </message>
    <message>
        <source>number of visemes k</source>
        <translation>Zahl der Viseme k</translation>
    </message>
    <message>
        <source>knee k = %1</source>
        <translation>Knie k = %1</translation>
    </message>
    <message>
        <source>chosen k = %1</source>
        <translation>gewählt k = %1</translation>
    </message>
    <message>
        <source>Dm (own median)</source>
        <translation>Dm (eigener Median)</translation>
    </message>
    <message>
        <source>Dn (nearest other)</source>
        <translation>Dn (nächstes anderes)</translation>
    </message>
    <message>
        <source>k = %1
Dm %2 (scaled %3)
Dn %4 (scaled %5)
Click to cluster into %1 visemes</source>
        <translation>k = %1
Dm %2 (skaliert %3)
Dn %4 (skaliert %5)
Klicken, um in %1 Viseme zu gruppieren</translation>
    </message>
</context>
<context>
    <name>dv::LabelIO</name>
    <message>
        <source>Praat TextGrid</source>
        <translation>Praat-TextGrid</translation>
    </message>
    <message>
        <source>TIMIT phone labels</source>
        <translation>TIMIT-Lautetiketten</translation>
    </message>
    <message>
        <source>TIMIT word labels</source>
        <translation>TIMIT-Wortetiketten</translation>
    </message>
    <message>
        <source>HTK label file</source>
        <translation>HTK-Etikettendatei</translation>
    </message>
    <message>
        <source>HTK master label file</source>
        <translation>HTK-Master-Etikettendatei</translation>
    </message>
    <message>
        <source>Festival segment file</source>
        <translation>Festival-Segmentdatei</translation>
    </message>
    <message>
        <source>GRID corpus word alignment</source>
        <translation>GRID-Korpus-Wortalignierung</translation>
    </message>
    <message>
        <source>All label files (%1)</source>
        <translation>Alle Etikettendateien (%1)</translation>
    </message>
    <message>
        <source>%1: unknown label format (by its extension)</source>
        <translation>%1: unbekanntes Etikettenformat (nach der Dateiendung)</translation>
    </message>
    <message>
        <source>no label format &quot;%1&quot; (is its plugin installed?)</source>
        <translation>kein Etikettenformat »%1« (ist sein Plugin installiert?)</translation>
    </message>
    <message>
        <source>the %1 plugin cannot read files</source>
        <translation>das Plugin %1 kann keine Dateien lesen</translation>
    </message>
    <message>
        <source>the %1 plugin cannot write files</source>
        <translation>das Plugin %1 kann keine Dateien schreiben</translation>
    </message>
    <message>
        <source>Buckeye phone labels</source>
        <translation>Buckeye-Lautetiketten</translation>
    </message>
    <message>
        <source>Buckeye word labels</source>
        <translation>Buckeye-Wortetiketten</translation>
    </message>
</context>
<context>
    <name>dv::LabellingEditor</name>
    <message>
        <source>Labelling</source>
        <translation>Etikettierung</translation>
    </message>
    <message>
        <source>The utterance being labelled</source>
        <translation>Die zu etikettierende Äußerung</translation>
    </message>
    <message>
        <source>Previous Frame</source>
        <translation>Vorheriges Bild</translation>
    </message>
    <message>
        <source>Play / Pause</source>
        <translation>Wiedergabe / Pause</translation>
    </message>
    <message>
        <source>Next Frame</source>
        <translation>Nächstes Bild</translation>
    </message>
    <message>
        <source>Play Selection</source>
        <translation>Auswahl abspielen</translation>
    </message>
    <message>
        <source>Play the selection (Tab)</source>
        <translation>Die Auswahl abspielen (Tab)</translation>
    </message>
    <message>
        <source>Zoom In</source>
        <translation>Vergrößern</translation>
    </message>
    <message>
        <source>Zoom Out</source>
        <translation>Verkleinern</translation>
    </message>
    <message>
        <source>Show All</source>
        <translation>Alles anzeigen</translation>
    </message>
    <message>
        <source>Zoom to Selection</source>
        <translation>Auf Auswahl zoomen</translation>
    </message>
    <message>
        <source>Snap to Frames</source>
        <translation>An Bildern einrasten</translation>
    </message>
    <message>
        <source>Put new and moved boundaries on video frame starts</source>
        <translation>Neue und verschobene Grenzen auf den Beginn von Videobildern setzen</translation>
    </message>
    <message>
        <source>Export Labels...</source>
        <translation>Etiketten exportieren …</translation>
    </message>
    <message>
        <source>No project is open.</source>
        <translation>Kein Projekt geöffnet.</translation>
    </message>
    <message>
        <source>The project has no utterances yet. Import some in the corpus editor.</source>
        <translation>Das Projekt hat noch keine Äußerungen. Importieren Sie welche im Korpus-Editor.</translation>
    </message>
    <message>
        <source>This utterance has no video.</source>
        <translation>Diese Äußerung hat kein Video.</translation>
    </message>
    <message>
        <source>Loading video...</source>
        <translation>Video wird geladen …</translation>
    </message>
    <message>
        <source>The video %1 cannot be shown.</source>
        <translation>Das Video %1 kann nicht angezeigt werden.</translation>
    </message>
    <message>
        <source>Export Labels of %1</source>
        <translation>Etiketten von %1 exportieren</translation>
    </message>
    <message>
        <source>Export Labels</source>
        <translation>Etiketten exportieren</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>%1 geschrieben</translation>
    </message>
    <message>
        <source>annotated</source>
        <translation>annotiert</translation>
    </message>
    <message>
        <source>tracked, flagged</source>
        <translation>verfolgt, markiert</translation>
    </message>
    <message>
        <source>tracked</source>
        <translation>verfolgt</translation>
    </message>
    <message>
        <source>Show Gestures</source>
        <translation>Gesten anzeigen</translation>
    </message>
    <message>
        <source>Show the gestures of discovery run %1 under the tiers (read-only)</source>
        <translation>Die Gesten des Entdeckungslaufs %1 unter den Ebenen anzeigen (schreibgeschützt)</translation>
    </message>
    <message>
        <source>The project has no gestures yet: cut them with &quot;dvtool segment&quot; or &quot;dvtool discover&quot;</source>
        <translation>Das Projekt hat noch keine Gesten: Schneiden Sie sie mit »dvtool segment« oder »dvtool discover«</translation>
    </message>
</context>
<context>
    <name>dv::LandmarkView</name>
    <message>
        <source>No video frame</source>
        <translation>Kein Videobild</translation>
    </message>
</context>
<context>
    <name>dv::LandmarksEditor</name>
    <message>
        <source>Landmarks</source>
        <translation>Landmarken</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source> Frame </source>
        <translation> Bild </translation>
    </message>
    <message>
        <source>Previous Annotated</source>
        <translation>Vorherige Annotation</translation>
    </message>
    <message>
        <source>Go to the previous annotated frame</source>
        <translation>Zum vorherigen annotierten Bild springen</translation>
    </message>
    <message>
        <source>Next Annotated</source>
        <translation>Nächste Annotation</translation>
    </message>
    <message>
        <source>Go to the next annotated frame</source>
        <translation>Zum nächsten annotierten Bild springen</translation>
    </message>
    <message>
        <source>Play / Pause</source>
        <translation>Wiedergabe / Pause</translation>
    </message>
    <message>
        <source>Play the video with the tracked mesh over it</source>
        <translation>Das Video mit darübergelegtem verfolgtem Netz abspielen</translation>
    </message>
    <message>
        <source>Place Mean Shape</source>
        <translation>Mittlere Form setzen</translation>
    </message>
    <message>
        <source>Put the model&apos;s mean shape (or a default mouth) on this frame</source>
        <translation>Die mittlere Form des Modells (oder einen Standardmund) auf dieses Bild setzen</translation>
    </message>
    <message>
        <source>Copy Nearest</source>
        <translation>Nächstgelegene kopieren</translation>
    </message>
    <message>
        <source>Copy the annotation of the nearest annotated frame</source>
        <translation>Die Annotation des nächstgelegenen annotierten Bildes kopieren</translation>
    </message>
    <message>
        <source>Fit AAM Here</source>
        <translation>AAM hier anpassen</translation>
    </message>
    <message>
        <source>Fit the appearance model to this frame, as a start to correct</source>
        <translation>Das AAM an dieses Bild anpassen, als Ausgangspunkt für eine Korrektur</translation>
    </message>
    <message>
        <source>Remove Annotation</source>
        <translation>Annotation entfernen</translation>
    </message>
    <message>
        <source>Remove this frame&apos;s annotation</source>
        <translation>Die Annotation dieses Bildes entfernen</translation>
    </message>
    <message>
        <source>Suggest Frames</source>
        <translation>Bilder vorschlagen</translation>
    </message>
    <message>
        <source>Suggest frames to annotate, spread over utterances and mouth shapes</source>
        <translation>Bilder zum Annotieren vorschlagen, verteilt über Äußerungen und Mundformen</translation>
    </message>
    <message>
        <source>Track Utterance</source>
        <translation>Äußerung verfolgen</translation>
    </message>
    <message>
        <source>Track this utterance with the appearance model</source>
        <translation>Diese Äußerung mit dem AAM verfolgen</translation>
    </message>
    <message>
        <source>Track All</source>
        <translation>Alle verfolgen</translation>
    </message>
    <message>
        <source>Track every utterance, on all cores</source>
        <translation>Alle Äußerungen verfolgen, auf allen Kernen</translation>
    </message>
    <message>
        <source>Mesh</source>
        <translation>Netz</translation>
    </message>
    <message>
        <source>Show the model&apos;s triangles</source>
        <translation>Die Dreiecke des Modells anzeigen</translation>
    </message>
    <message>
        <source>frame %1</source>
        <translation>Bild %1</translation>
    </message>
    <message>
        <source>annotated (%1)</source>
        <translation>annotiert (%1)</translation>
    </message>
    <message>
        <source>tracked, flagged (residual %1)</source>
        <translation>verfolgt, markiert (Residuum %1)</translation>
    </message>
    <message>
        <source>tracked (residual %1)</source>
        <translation>verfolgt (Residuum %1)</translation>
    </message>
    <message>
        <source>not annotated</source>
        <translation>nicht annotiert</translation>
    </message>
    <message>
        <source>frame %1 · annotated (%2)</source>
        <translation>Bild %1 · annotiert (%2)</translation>
    </message>
    <message>
        <source>frame %1 · flagged, residual %2</source>
        <translation>Bild %1 · markiert, Residuum %2</translation>
    </message>
    <message>
        <source>suggested: %1, frame %2</source>
        <translation>vorgeschlagen: %1, Bild %2</translation>
    </message>
    <message>
        <source>There is no annotated frame to copy yet.</source>
        <translation>Es gibt noch kein annotiertes Bild zum Kopieren.</translation>
    </message>
    <message>
        <source>Copy Nearest Annotation</source>
        <translation>Nächstgelegene Annotation kopieren</translation>
    </message>
    <message>
        <source>There is no appearance model yet: build one in the model editor.</source>
        <translation>Es gibt noch kein AAM: Erstellen Sie eines im Modell-Editor.</translation>
    </message>
    <message>
        <source>Place a shape first (Place Mean Shape), then fit from it.</source>
        <translation>Setzen Sie zuerst eine Form (Mittlere Form setzen) und passen Sie dann ausgehend davon an.</translation>
    </message>
    <message>
        <source>Fitted in %1 iterations, residual %2%3</source>
        <translation>In %1 Iterationen angepasst, Residuum %2%3</translation>
    </message>
    <message>
        <source> (looks wrong: correct it)</source>
        <translation> (sieht falsch aus: bitte korrigieren)</translation>
    </message>
    <message>
        <source>Looking for frames worth annotating...</source>
        <translation>Bilder, deren Annotation sich lohnt, werden gesucht …</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) suggested in the Frames list</source>
        <translation>
            <numerusform>%n Bild in der Liste »Bilder« vorgeschlagen</numerusform>
            <numerusform>%n Bilder in der Liste »Bilder« vorgeschlagen</numerusform>
        </translation>
    </message>
    <message>
        <source>Tracking...</source>
        <translation>Wird verfolgt …</translation>
    </message>
    <message>
        <source>No annotated frame after this one in %1.</source>
        <translation>Kein annotiertes Bild nach diesem in %1.</translation>
    </message>
    <message>
        <source>No annotated frame before this one in %1.</source>
        <translation>Kein annotiertes Bild vor diesem in %1.</translation>
    </message>
    <message>
        <source>Tracking cancelled; the previous tracks are kept.</source>
        <translation>Verfolgung abgebrochen; die bisherigen Verfolgungsergebnisse bleiben erhalten.</translation>
    </message>
    <message numerus="yes">
        <source>Tracked %n frame(s), %1 flagged, %2 frames/s</source>
        <translation>
            <numerusform>%n Bild verfolgt, %1 markiert, %2 Bilder/s</numerusform>
            <numerusform>%n Bilder verfolgt, %1 markiert, %2 Bilder/s</numerusform>
        </translation>
    </message>
    <message>
        <source>Tracking</source>
        <translation>Verfolgung</translation>
    </message>
    <message>
        <source>Export Track...</source>
        <translation>Spur exportieren...</translation>
    </message>
    <message>
        <source>Write the tracked points, flags, residuals and c as CSV or .pts files</source>
        <translation>Die verfolgten Punkte, Markierungen, Residuen und c als CSV- oder .pts-Dateien schreiben</translation>
    </message>
    <message>
        <source>Export as dlib XML...</source>
        <translation>Als dlib-XML exportieren...</translation>
    </message>
    <message>
        <source>Write the image set&apos;s landmarks as one dlib/imglab XML file</source>
        <translation>Die Landmarken des Bildsatzes als eine dlib/imglab-XML-Datei schreiben</translation>
    </message>
    <message>
        <source>Export as .pts...</source>
        <translation>Als .pts exportieren...</translation>
    </message>
    <message>
        <source>Write the image set&apos;s landmarks as .pts files, with the images, into a folder</source>
        <translation>Die Landmarken des Bildsatzes als .pts-Dateien zusammen mit den Bildern in einen Ordner schreiben</translation>
    </message>
    <message>
        <source>There is no annotated image to copy yet.</source>
        <translation>Es gibt noch kein annotiertes Bild zum Kopieren.</translation>
    </message>
    <message>
        <source>Tracking is for utterances; an image set&apos;s images are fitted one by one (Fit AAM Here).</source>
        <translation>Verfolgen ist für Äußerungen gedacht; die Bilder eines Bildsatzes werden einzeln angepasst (AAM hier anpassen).</translation>
    </message>
    <message>
        <source>Images: %1 (%2)</source>
        <translation>Bilder: %1 (%2)</translation>
    </message>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation>%1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>%1 · annotated (%2)</source>
        <translation>%1 · annotiert (%2)</translation>
    </message>
    <message>
        <source>%1 · not annotated</source>
        <translation>%1 · nicht annotiert</translation>
    </message>
    <message>
        <source>suggested: %1</source>
        <translation>vorgeschlagen: %1</translation>
    </message>
    <message>
        <source>No annotated image after this one.</source>
        <translation>Kein annotiertes Bild nach diesem.</translation>
    </message>
    <message>
        <source>No annotated image before this one.</source>
        <translation>Kein annotiertes Bild vor diesem.</translation>
    </message>
    <message>
        <source>Looking for images worth annotating...</source>
        <translation>Bilder, deren Annotation sich lohnt, werden gesucht...</translation>
    </message>
    <message numerus="yes">
        <source>%n image(s) suggested in the Frames list</source>
        <translation>
            <numerusform>%n Bild in der Liste »Bilder« vorgeschlagen</numerusform>
            <numerusform>%n Bilder in der Liste »Bilder« vorgeschlagen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n image(s) to %1 (parts 00-33 of the 34-point scheme)</source>
        <translation>
            <numerusform>%n Bild nach %1 geschrieben (Teile 00-33 des 34-Punkte-Schemas)</numerusform>
            <numerusform>%n Bilder nach %1 geschrieben (Teile 00-33 des 34-Punkte-Schemas)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n .pts file(s) and the images to %1 (34 points: not iBUG-68)</source>
        <translation>
            <numerusform>%n .pts-Datei und die Bilder nach %1 geschrieben (34 Punkte: nicht iBUG-68)</numerusform>
            <numerusform>%n .pts-Dateien und die Bilder nach %1 geschrieben (34 Punkte: nicht iBUG-68)</numerusform>
        </translation>
    </message>
    <message>
        <source>Export as dlib XML</source>
        <translation>Als dlib-XML exportieren</translation>
    </message>
    <message>
        <source>dlib/imglab XML (*.xml)</source>
        <translation>dlib/imglab-XML (*.xml)</translation>
    </message>
    <message>
        <source>Export as .pts files into a folder</source>
        <translation>Als .pts-Dateien in einen Ordner exportieren</translation>
    </message>
</context>
<context>
    <name>dv::MainWindow</name>
    <message>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>&lt;nothing done&gt;</source>
        <translation>&lt;keine Änderungen&gt;</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>Some plugins were not loaded: %1</source>
        <translation>Einige Plugins wurden nicht geladen: %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;New Project...</source>
        <translation>&amp;Neues Projekt …</translation>
    </message>
    <message>
        <source>&amp;Open Project...</source>
        <translation>Projekt ö&amp;ffnen …</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Close Project</source>
        <translation>Projekt &amp;schließen</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>Editors</source>
        <translation>Editoren</translation>
    </message>
    <message>
        <source>%1 editor (%2)</source>
        <translation>Editor: %1 (%2)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About DV Studio</source>
        <translation>Ü&amp;ber DV Studio</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>Project</source>
        <translation>Projekt</translation>
    </message>
    <message>
        <source>Open Project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>New Project</source>
        <translation>Neues Projekt</translation>
    </message>
    <message>
        <source>DV Studio projects (*.dvproj);;All files (*)</source>
        <translation>Projekte von DV Studio (*.dvproj);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>DV Studio projects (*.dvproj)</source>
        <translation>Projekte von DV Studio (*.dvproj)</translation>
    </message>
    <message>
        <source>DV Studio</source>
        <translation>DV Studio</translation>
    </message>
    <message>
        <source>%1 — DV Studio</source>
        <translation>%1 — DV Studio</translation>
    </message>
    <message>
        <source>About DV Studio</source>
        <translation>Über DV Studio</translation>
    </message>
    <message>
        <source>&lt;h3&gt;DV Studio %1&lt;/h3&gt;&lt;p&gt;Dynamic visemes from speech video, and speech animation from dynamic visemes, after Taylor, Mahler, Theobald and Matthews, &lt;i&gt;Dynamic Units of Visual Speech&lt;/i&gt; (SCA 2012).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;DV Studio %1&lt;/h3&gt;&lt;p&gt;Dynamische Viseme aus Sprachvideos und Sprachanimation aus dynamischen Visemen, nach Taylor, Mahler, Theobald und Matthews, &lt;i&gt;Dynamic Units of Visual Speech&lt;/i&gt; (SCA 2012).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>New Project from &amp;Sample Corpus...</source>
        <translation>Neues Projekt aus Beispiel&amp;korpus …</translation>
    </message>
    <message>
        <source>New Project from Sample Corpus</source>
        <translation>Neues Projekt aus Beispielkorpus</translation>
    </message>
    <message>
        <source>%1 already exists; choose another name.</source>
        <translation>%1 existiert bereits; wählen Sie einen anderen Namen.</translation>
    </message>
    <message>
        <source>Making the synthetic sample corpus...</source>
        <translation>Das synthetische Beispielkorpus wird erzeugt …</translation>
    </message>
    <message numerus="yes">
        <source>Cancelled: the project holds the %n utterance(s) imported before that</source>
        <translation>
            <numerusform>Abgebrochen: Das Projekt enthält die %n zuvor importierte Äußerung</numerusform>
            <numerusform>Abgebrochen: Das Projekt enthält die %n zuvor importierten Äußerungen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Made %n synthetic utterance(s) in %1</source>
        <translation>
            <numerusform>%n synthetische Äußerung in %1 erzeugt</numerusform>
            <numerusform>%n synthetische Äußerungen in %1 erzeugt</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>dv::MayaAnimPlugin</name>
    <message>
        <source>Maya animation curves</source>
        <translation>Maya-Animationskurven</translation>
    </message>
    <message>
        <source>the blendShape node the weights belong to</source>
        <translation>der blendShape-Knoten, zu dem die Gewichte gehören</translation>
    </message>
    <message>
        <source>the Maya version written in the header</source>
        <translation>die im Dateikopf angegebene Maya-Version</translation>
    </message>
    <message>
        <source>%1: the Maya .anim exporter has no option &quot;%2&quot; (it has node and mayaVersion)</source>
        <translation>%1: der Maya-.anim-Exporter hat keine Option »%2« (er hat node und mayaVersion)</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a Maya node name</source>
        <translation>%1: »%2« ist kein Maya-Knotenname</translation>
    </message>
</context>
<context>
    <name>dv::MergeVisemes</name>
    <message>
        <source>Merge %1 into %2</source>
        <translation>%1 mit %2 zusammenführen</translation>
    </message>
</context>
<context>
    <name>dv::ModelEditor</name>
    <message>
        <source>&amp;Build Model</source>
        <translation>Modell &amp;erstellen</translation>
    </message>
    <message>
        <source>&amp;Reset to Mean</source>
        <translation>Auf &amp;Mittelwert zurücksetzen</translation>
    </message>
    <message>
        <source>The shape modes keep this much of the shape variance (the paper: 95%)</source>
        <translation>Anteil der Formvarianz, den die Formmoden behalten (Originalarbeit: 95 %)</translation>
    </message>
    <message>
        <source>Each appearance segment keeps this much of its variance (the paper: 95%)</source>
        <translation>Anteil seiner Varianz, den jedes Erscheinungssegment behält (Originalarbeit: 95 %)</translation>
    </message>
    <message>
        <source>Dimension of c, the combined parameters of each frame (the paper: 20)</source>
        <translation>Dimension von c, den kombinierten Parametern jedes Bildes (Originalarbeit: 20)</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Resolution levels for fitting: more levels find the face from further away</source>
        <translation>Auflösungsstufen für die Anpassung: Mit mehr Stufen wird das Gesicht auch von weiter entfernten Startpositionen aus gefunden</translation>
    </message>
    <message>
        <source>Build settings</source>
        <translation>Einstellungen für die Modellerstellung</translation>
    </message>
    <message>
        <source>Shape variance:</source>
        <translation>Formvarianz:</translation>
    </message>
    <message>
        <source>Appearance variance:</source>
        <translation>Erscheinungsvarianz:</translation>
    </message>
    <message>
        <source>Combined modes (c):</source>
        <translation>Kombinierte Moden (c):</translation>
    </message>
    <message>
        <source>Pyramid levels:</source>
        <translation>Pyramidenstufen:</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Mode</translation>
    </message>
    <message>
        <source>Variance</source>
        <translation>Varianz</translation>
    </message>
    <message>
        <source>Cumulative</source>
        <translation>Kumuliert</translation>
    </message>
    <message>
        <source>&lt;b&gt;Mode explorer&lt;/b&gt;: the model instance for the modes&apos; values, live</source>
        <translation>&lt;b&gt;Moden-Explorer&lt;/b&gt;: die Modellinstanz zu den Werten der Moden, live</translation>
    </message>
    <message>
        <source>No project is open.</source>
        <translation>Kein Projekt geöffnet.</translation>
    </message>
    <message numerus="yes">
        <source>%n annotated frame(s) in the project.</source>
        <translation>
            <numerusform>%n annotiertes Bild im Projekt.</numerusform>
            <numerusform>%n annotierte Bilder im Projekt.</numerusform>
        </translation>
    </message>
    <message>
        <source>Annotate at least 3 frames in the landmarks editor to build a model.</source>
        <translation>Annotieren Sie mindestens 3 Bilder im Landmarken-Editor, um ein Modell zu erstellen.</translation>
    </message>
    <message>
        <source>Model %1</source>
        <translation>Modell %1</translation>
    </message>
    <message>
        <source>shape</source>
        <translation>Form</translation>
    </message>
    <message>
        <source>inner mouth</source>
        <translation>Mundinneres</translation>
    </message>
    <message>
        <source>face</source>
        <translation>Gesicht</translation>
    </message>
    <message>
        <source>combined</source>
        <translation>kombiniert</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>No model yet: build one from the annotated frames.</source>
        <translation>Noch kein Modell: Erstellen Sie eines aus den annotierten Bildern.</translation>
    </message>
    <message>
        <source>Shape %1</source>
        <translation>Form %1</translation>
    </message>
    <message>
        <source>Inner mouth %1</source>
        <translation>Mundinneres %1</translation>
    </message>
    <message>
        <source>Face %1</source>
        <translation>Gesicht %1</translation>
    </message>
    <message>
        <source>Combined c%1</source>
        <translation>Kombiniert c%1</translation>
    </message>
    <message>
        <source>Standard deviations of this mode, from -3 to +3</source>
        <translation>Standardabweichungen dieser Mode, von -3 bis +3</translation>
    </message>
    <message>
        <source>%1 sd</source>
        <translation>%1 σ</translation>
    </message>
    <message>
        <source>Building the appearance model...</source>
        <translation>Das AAM wird erstellt …</translation>
    </message>
    <message>
        <source>Building the model was cancelled.</source>
        <translation>Die Modellerstellung wurde abgebrochen.</translation>
    </message>
    <message>
        <source>Built the appearance model.</source>
        <translation>Das AAM wurde erstellt.</translation>
    </message>
    <message>
        <source>Width in pixels of the mean-shape mesh the appearance is sampled on</source>
        <translation>Breite des Netzes der mittleren Form in Pixeln, auf dem die Erscheinung abgetastet wird</translation>
    </message>
    <message>
        <source>Reference width:</source>
        <translation>Referenzbreite:</translation>
    </message>
    <message>
        <source>The stored model cannot be used.</source>
        <translation>Das gespeicherte Modell kann nicht verwendet werden.</translation>
    </message>
    <message>
        <source>The stored model cannot be used: build it again.</source>
        <translation>Das gespeicherte Modell kann nicht verwendet werden: Erstellen Sie es neu.</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Automatisch</translation>
    </message>
    <message>
        <source>A band outside the jaw line that the appearance covers too, as a share of each jaw point&apos;s distance from the mouth. Automatic: 35% from video frames only, none when photos are among the training images</source>
        <translation>Ein Band außerhalb der Kieferlinie, das die Erscheinung mit abdeckt, als Anteil des Abstands jedes Kieferpunkts vom Mund. Automatisch: 35 % nur aus Videobildern, keins, wenn Fotos unter den Trainingsbildern sind</translation>
    </message>
    <message>
        <source>Jaw rim:</source>
        <translation>Kieferrand:</translation>
    </message>
</context>
<context>
    <name>dv::MoveBoundary</name>
    <message>
        <source>Move Boundary</source>
        <translation>Grenze verschieben</translation>
    </message>
</context>
<context>
    <name>dv::MoveGestureToViseme</name>
    <message>
        <source>Move Gesture to %1</source>
        <translation>Geste nach %1 verschieben</translation>
    </message>
</context>
<context>
    <name>dv::MoveLandmarks</name>
    <message>
        <source>Move Landmarks</source>
        <translation>Landmarken verschieben</translation>
    </message>
</context>
<context>
    <name>dv::PhoneStrip</name>
    <message>
        <source>Choose a member to see its phones</source>
        <translation>Ein Mitglied wählen, um seine Laute zu sehen</translation>
    </message>
</context>
<context>
    <name>dv::Playback</name>
    <message>
        <source>No audio output device: playing without sound</source>
        <translation>Kein Audio-Ausgabegerät: Wiedergabe ohne Ton</translation>
    </message>
    <message>
        <source>The audio device refused to play (%1): playing without sound</source>
        <translation>Das Audiogerät verweigert die Wiedergabe (%1): Wiedergabe ohne Ton</translation>
    </message>
</context>
<context>
    <name>dv::PluginManager</name>
    <message>
        <source>not a Qt plugin, or built with another Qt version (%1)</source>
        <translation>kein Qt-Plugin oder mit einer anderen Qt-Version erstellt (%1)</translation>
    </message>
    <message>
        <source>implements the interface &quot;%1&quot;, which this DV Studio does not know</source>
        <translation>implementiert die Schnittstelle »%1«, die dieses DV Studio nicht kennt</translation>
    </message>
    <message>
        <source>was built for version %1 of the label-format plugin interface; this DV Studio provides version %2. Rebuild the plugin against this version of DV Studio.</source>
        <translation>wurde für Version %1 der Plugin-Schnittstelle für Etikettenformate erstellt; dieses DV Studio bietet Version %2. Erstellen Sie das Plugin für diese Version von DV Studio neu.</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>cannot be loaded: %1</source>
        <translation>kann nicht geladen werden: %1</translation>
    </message>
    <message>
        <source>declares the label-format interface but does not implement it</source>
        <translation>deklariert die Schnittstelle für Etikettenformate, implementiert sie aber nicht</translation>
    </message>
    <message>
        <source>provides the format &quot;%1&quot;, which an earlier plugin already provides</source>
        <translation>stellt das Format »%1« bereit, das bereits ein früheres Plugin bereitstellt</translation>
    </message>
    <message>
        <source>was built for version %1 of the curve-exporter plugin interface; this DV Studio provides version %2. Rebuild the plugin against this version of DV Studio.</source>
        <translation>wurde für Version %1 der Plugin-Schnittstelle für Kurvenexporter erstellt; dieses DV Studio bietet Version %2. Erstellen Sie das Plugin für diese Version von DV Studio neu.</translation>
    </message>
    <message>
        <source>declares the curve-exporter interface but does not implement it</source>
        <translation>deklariert die Schnittstelle für Kurvenexporter, implementiert sie aber nicht</translation>
    </message>
    <message>
        <source>provides the curve format &quot;%1&quot;, which an earlier plugin already provides</source>
        <translation>stellt das Kurvenformat »%1« bereit, das bereits ein früheres Plugin bereitstellt</translation>
    </message>
</context>
<context>
    <name>dv::ProjectDocument</name>
    <message>
        <source>%1 is running: wait for it to finish, or cancel it, before editing.</source>
        <translation>%1 läuft: Warten Sie, bis es fertig ist, oder brechen Sie es ab, bevor Sie bearbeiten.</translation>
    </message>
    <message>
        <source>%1 is running already.</source>
        <translation>%1 läuft bereits.</translation>
    </message>
</context>
<context>
    <name>dv::RecentFiles</name>
    <message>
        <source>No recent projects</source>
        <translation>Keine zuletzt geöffneten Projekte</translation>
    </message>
    <message>
        <source>&amp;Clear List</source>
        <translation>Liste &amp;leeren</translation>
    </message>
</context>
<context>
    <name>dv::RemoveBoundary</name>
    <message>
        <source>Remove Boundary</source>
        <translation>Grenze entfernen</translation>
    </message>
</context>
<context>
    <name>dv::RenameInterval</name>
    <message>
        <source>Rename Interval</source>
        <translation>Intervall umbenennen</translation>
    </message>
</context>
<context>
    <name>dv::RenameViseme</name>
    <message>
        <source>Rename %1</source>
        <translation>%1 umbenennen</translation>
    </message>
</context>
<context>
    <name>dv::ResidualPlot</name>
    <message>
        <source>Not tracked yet</source>
        <translation>Noch nicht verfolgt</translation>
    </message>
    <message>
        <source>fit residual</source>
        <translation>Anpassungsresiduum</translation>
    </message>
</context>
<context>
    <name>dv::RigControls</name>
    <message>
        <source>Filter controls</source>
        <translation>Regler filtern</translation>
    </message>
    <message>
        <source>Reset to neutral</source>
        <translation>Auf neutral zurücksetzen</translation>
    </message>
    <message>
        <source>Put every control back to its neutral value</source>
        <translation>Alle Regler auf ihren Neutralwert zurücksetzen</translation>
    </message>
    <message>
        <source>%1: %2 to %3, neutral %4</source>
        <translation>%1: %2 bis %3, neutral %4</translation>
    </message>
    <message>
        <source>No controls</source>
        <translation>Keine Regler</translation>
    </message>
    <message numerus="yes">
        <source>%n control(s)</source>
        <translation>
            <numerusform>%n Regler</numerusform>
            <numerusform>%n Regler</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n control(s)</source>
        <translation>
            <numerusform>%1 von %n Regler</numerusform>
            <numerusform>%1 von %n Reglern</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>dv::RigEditor</name>
    <message>
        <source>&amp;Import Rig...</source>
        <translation>Rig &amp;importieren...</translation>
    </message>
    <message>
        <source>Add &amp;Sample Rig</source>
        <translation>Beispiel-&amp;Rig hinzufügen</translation>
    </message>
    <message>
        <source>&amp;Pick on Mesh</source>
        <translation>Auf dem &amp;Netz wählen</translation>
    </message>
    <message>
        <source>Clear Point</source>
        <translation>Punkt zurücksetzen</translation>
    </message>
    <message>
        <source>&amp;Fit Mapping</source>
        <translation>Zuordnung an&amp;passen</translation>
    </message>
    <message>
        <source>Pla&amp;y</source>
        <translation>Abspie&amp;len</translation>
    </message>
    <message>
        <source>Spea&amp;k on Rig</source>
        <translation>Auf dem Rig &amp;sprechen</translation>
    </message>
    <message>
        <source>Rig</source>
        <translation>Rig</translation>
    </message>
    <message>
        <source>Rigs</source>
        <translation>Rigs</translation>
    </message>
    <message>
        <source>Landmark Vertices</source>
        <translation>Landmarken-Vertices</translation>
    </message>
    <message>
        <source>Click the mesh to mark the vertex of the selected point</source>
        <translation>Auf das Netz klicken, um den Vertex des ausgewählten Punkts zu markieren</translation>
    </message>
    <message>
        <source>Geometric Mapping</source>
        <translation>Geometrische Zuordnung</translation>
    </message>
    <message>
        <source>Fit the mapping from the AAM to this rig&apos;s controls and fill its viseme curves</source>
        <translation>Die Zuordnung vom AAM zu den Reglern dieses Rigs anpassen und seine Visemkurven füllen</translation>
    </message>
    <message>
        <source>Viseme:</source>
        <translation>Visem:</translation>
    </message>
    <message>
        <source>Type a sentence to play on the rig</source>
        <translation>Einen Satz zum Abspielen auf dem Rig eingeben</translation>
    </message>
    <message>
        <source>Import Rig</source>
        <translation>Rig importieren</translation>
    </message>
    <message>
        <source>Rigs (*.gltf *.glb *.vrm *.obj);;All files (*)</source>
        <translation>Rigs (*.gltf *.glb *.vrm *.obj);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Sto&amp;p</source>
        <translation>Anhal&amp;ten</translation>
    </message>
    <message>
        <source>No project is open.</source>
        <translation>Kein Projekt ist geöffnet.</translation>
    </message>
    <message numerus="yes">
        <source>%1 (%n controls)</source>
        <translation>
            <numerusform>%1 (%n Regler)</numerusform>
            <numerusform>%1 (%n Regler)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 vertices in %n parts</source>
        <translation>
            <numerusform>%1 Vertices in %n Teilnetz</numerusform>
            <numerusform>%1 Vertices in %n Teilnetzen</numerusform>
        </translation>
    </message>
    <message>
        <source>This project has no rig yet: import one, or add the sample rig.</source>
        <translation>Dieses Projekt hat noch kein Rig: Importieren Sie eines oder fügen Sie das Beispiel-Rig hinzu.</translation>
    </message>
    <message>
        <source>Rig %1 cannot be shown.</source>
        <translation>Rig %1 kann nicht angezeigt werden.</translation>
    </message>
    <message>
        <source>not marked</source>
        <translation>nicht markiert</translation>
    </message>
    <message>
        <source>part %1, vertex %2</source>
        <translation>Teilnetz %1, Vertex %2</translation>
    </message>
    <message>
        <source>vertex %1</source>
        <translation>Vertex %1</translation>
    </message>
    <message>
        <source>%1. %2 — %3</source>
        <translation>%1. %2 — %3</translation>
    </message>
    <message>
        <source>Choose a landmark point first, then click the mesh.</source>
        <translation>Wählen Sie zuerst einen Landmarkenpunkt und klicken Sie dann auf das Netz.</translation>
    </message>
    <message>
        <source>V%1 (edited)</source>
        <translation>V%1 (bearbeitet)</translation>
    </message>
    <message>
        <source>V%1</source>
        <translation>V%1</translation>
    </message>
    <message>
        <source>No viseme model yet: the rig has no viseme curves to edit.</source>
        <translation>Noch kein Visemmodell: Das Rig hat keine Visemkurven zum Bearbeiten.</translation>
    </message>
    <message>
        <source>This rig has no curves for viseme model version %1: fit the mapping to fill them.</source>
        <translation>Dieses Rig hat keine Kurven für die Visemmodell-Version %1: Passen Sie die Zuordnung an, um sie zu füllen.</translation>
    </message>
    <message>
        <source>This rig has no curves for viseme V%1.</source>
        <translation>Dieses Rig hat keine Kurven für das Visem V%1.</translation>
    </message>
    <message numerus="yes">
        <source>Viseme model version %1: %n visemes with curves.</source>
        <translation>
            <numerusform>Visemmodell-Version %1: %n Visem mit Kurven.</numerusform>
            <numerusform>Visemmodell-Version %1: %n Viseme mit Kurven.</numerusform>
        </translation>
    </message>
    <message>
        <source>Nothing to play: this rig has no viseme curves, and no sentence was spoken.</source>
        <translation>Nichts abzuspielen: Dieses Rig hat keine Visemkurven, und es wurde kein Satz gesprochen.</translation>
    </message>
    <message>
        <source>Reading the viseme model...</source>
        <translation>Visemmodell wird gelesen...</translation>
    </message>
    <message>
        <source>Reading the viseme model was cancelled.</source>
        <translation>Das Lesen des Visemmodells wurde abgebrochen.</translation>
    </message>
    <message>
        <source>No sentence can be played yet: %1</source>
        <translation>Es kann noch kein Satz abgespielt werden: %1</translation>
    </message>
    <message>
        <source>Type a sentence first.</source>
        <translation>Zuerst einen Satz eingeben.</translation>
    </message>
    <message>
        <source>No folder for the spoken audio: %1</source>
        <translation>Kein Ordner für die gesprochene Tonspur: %1</translation>
    </message>
    <message>
        <source>Speaking the sentence...</source>
        <translation>Der Satz wird gesprochen...</translation>
    </message>
    <message>
        <source>Speaking was cancelled.</source>
        <translation>Das Sprechen wurde abgebrochen.</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: %2 s of curves for the rig; Play plays it with its sound.</source>
        <translation>„%1“: %2 s Kurven für das Rig; „Abspielen“ spielt sie mit Ton ab.</translation>
    </message>
    <message>
        <source>The rig from %1 was not stored (see the message).</source>
        <translation>Das Rig aus %1 wurde nicht gespeichert (siehe die Meldung).</translation>
    </message>
    <message numerus="yes">
        <source>Imported &apos;%1&apos;: %n controls; mark its landmark vertices next.</source>
        <translation>
            <numerusform>»%1« importiert: %n Regler; markieren Sie als Nächstes seine Landmarken-Vertices.</numerusform>
            <numerusform>»%1« importiert: %n Regler; markieren Sie als Nächstes seine Landmarken-Vertices.</numerusform>
        </translation>
    </message>
    <message>
        <source>Added the sample rig &apos;%1&apos; with its 34 landmark vertices marked.</source>
        <translation>Beispiel-Rig »%1« mit seinen 34 markierten Landmarken-Vertices hinzugefügt.</translation>
    </message>
    <message>
        <source>Fitting the geometric mapping...</source>
        <translation>Die geometrische Zuordnung wird angepasst...</translation>
    </message>
    <message>
        <source>Fitting the mapping was cancelled.</source>
        <translation>Das Anpassen der Zuordnung wurde abgebrochen.</translation>
    </message>
    <message numerus="yes">
        <source>Fitted on %1 training frames.
Landmark RMS: median %2, p95 %3
(mouth widths).
%4 ms per frame.
Curves filled for %n visemes,
%5 edited ones kept.</source>
        <translation>
            <numerusform>Auf %1 Trainingsbildern angepasst.
Landmarken-RMS: Median %2, p95 %3
(Mundbreiten).
%4 ms je Bild.
Kurven für %n Visem gefüllt,
%5 bearbeitete behalten.</numerusform>
            <numerusform>Auf %1 Trainingsbildern angepasst.
Landmarken-RMS: Median %2, p95 %3
(Mundbreiten).
%4 ms je Bild.
Kurven für %n Viseme gefüllt,
%5 bearbeitete behalten.</numerusform>
        </translation>
    </message>
    <message>
        <source>The 3D view needs OpenGL, which this display platform does not have.</source>
        <translation>Die 3D-Ansicht braucht OpenGL, das diese Anzeigeplattform nicht bietet.</translation>
    </message>
</context>
<context>
    <name>dv::SampleCorpusDialog</name>
    <message>
        <source>New Project from Sample Corpus</source>
        <translation>Neues Projekt aus Beispielkorpus</translation>
    </message>
    <message>
        <source>The sample corpus is &lt;b&gt;synthetic&lt;/b&gt;: a rendered talking mouth speaking Harvard sentences with Festival&apos;s voice, with the true landmarks and articulation of every frame. It is for trying the studio and testing the pipeline; no person was recorded.</source>
        <translation>Das Beispielkorpus ist &lt;b&gt;synthetisch&lt;/b&gt;: ein gerenderter sprechender Mund, der Harvard-Sätze mit der Stimme von Festival spricht, mit den exakten Landmarken und der Artikulation jedes Bildes. Es dient zum Ausprobieren des Studios und zum Testen der Verarbeitungskette; es wurde keine Person aufgenommen.</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen …</translation>
    </message>
    <message>
        <source>About 3 seconds of speech each; 100 sentences take well under a minute to make</source>
        <translation>Jeweils etwa 3 Sekunden Sprache; 100 Sätze sind in deutlich unter einer Minute erzeugt</translation>
    </message>
    <message>
        <source>The same seed makes the same corpus</source>
        <translation>Derselbe Startwert erzeugt dasselbe Korpus</translation>
    </message>
    <message>
        <source>320 × 240</source>
        <translation>320 × 240</translation>
    </message>
    <message>
        <source>640 × 480</source>
        <translation>640 × 480</translation>
    </message>
    <message>
        <source>&amp;Project file:</source>
        <translation>&amp;Projektdatei:</translation>
    </message>
    <message>
        <source>&amp;Sentences:</source>
        <translation>&amp;Sätze:</translation>
    </message>
    <message>
        <source>S&amp;eed:</source>
        <translation>S&amp;tartwert:</translation>
    </message>
    <message>
        <source>&amp;Frame size:</source>
        <translation>&amp;Bildgröße:</translation>
    </message>
    <message>
        <source>&amp;Create</source>
        <translation>&amp;Erstellen</translation>
    </message>
    <message>
        <source>Sample Project</source>
        <translation>Beispielprojekt</translation>
    </message>
    <message>
        <source>DV Studio projects (*.dvproj)</source>
        <translation>Projekte von DV Studio (*.dvproj)</translation>
    </message>
</context>
<context>
    <name>dv::SetCorrespondence</name>
    <message>
        <source>Mark Landmark Vertex</source>
        <translation>Landmarken-Vertex markieren</translation>
    </message>
    <message>
        <source>Clear Landmark Vertex</source>
        <translation>Landmarken-Vertex entfernen</translation>
    </message>
</context>
<context>
    <name>dv::SplitViseme</name>
    <message>
        <source>Split %1</source>
        <translation>%1 teilen</translation>
    </message>
</context>
<context>
    <name>dv::TierEditTool</name>
    <message>
        <source>Select a tier first.</source>
        <translation>Wählen Sie zuerst eine Ebene aus.</translation>
    </message>
    <message>
        <source>Tier &quot;%1&quot; is a point tier; boundaries belong to interval tiers.</source>
        <translation>Ebene »%1« ist eine Punktebene; Grenzen gehören zu Intervallebenen.</translation>
    </message>
    <message>
        <source>There is already a boundary at %1 s on tier &quot;%2&quot;.</source>
        <translation>Auf Ebene »%2« gibt es bei %1 s bereits eine Grenze.</translation>
    </message>
    <message>
        <source>Select a boundary first: click it, or use Shift+Left/Right.</source>
        <translation>Wählen Sie zuerst eine Grenze aus: Klicken Sie sie an oder verwenden Sie Umschalt+Links/Rechts.</translation>
    </message>
    <message>
        <source>The boundary cannot move past its neighbours.</source>
        <translation>Die Grenze kann nicht über ihre Nachbargrenzen hinaus verschoben werden.</translation>
    </message>
    <message>
        <source>Select an interval first.</source>
        <translation>Wählen Sie zuerst ein Intervall aus.</translation>
    </message>
</context>
<context>
    <name>dv::TimelineRow</name>
    <message>
        <source>seconds</source>
        <translation>Sekunden</translation>
    </message>
    <message>
        <source>waveform</source>
        <translation>Wellenform</translation>
    </message>
</context>
<context>
    <name>dv::TimelineView</name>
    <message>
        <source>No utterance selected</source>
        <translation>Keine Äußerung ausgewählt</translation>
    </message>
    <message>
        <source>This utterance has no tiers: import a label file for it.</source>
        <translation>Diese Äußerung hat keine Ebenen: Importieren Sie eine Etikettendatei dafür.</translation>
    </message>
    <message>
        <source>Select an interval first.</source>
        <translation>Wählen Sie zuerst ein Intervall aus.</translation>
    </message>
    <message>
        <source>Gesture %1 of %2 (discovery run %3)</source>
        <translation>Geste %1 von %2 (Entdeckungslauf %3)</translation>
    </message>
    <message numerus="yes">
        <source>Frames %1 to %2: %n frame(s), %3 s</source>
        <translation>
            <numerusform>Bilder %1 bis %2: %n Bild, %3 s</numerusform>
            <numerusform>Bilder %1 bis %2: %n Bilder, %3 s</numerusform>
        </translation>
    </message>
    <message>
        <source>Overlaps no labelled phone</source>
        <translation>Überlappt keinen beschrifteten Laut</translation>
    </message>
    <message>
        <source>Phones: %1</source>
        <translation>Laute: %1</translation>
    </message>
    <message>
        <source>Flagged frames %1: interpolated before cutting, no boundary beside them</source>
        <translation>Markierte Bilder %1: vor dem Schneiden interpoliert, keine Grenze daneben</translation>
    </message>
    <message>
        <source>Has flagged frames: interpolated before cutting, no boundary beside them</source>
        <translation>Enthält markierte Bilder: vor dem Schneiden interpoliert, keine Grenze daneben</translation>
    </message>
    <message>
        <source>gestures</source>
        <translation>Gesten</translation>
    </message>
    <message>
        <source>run %1</source>
        <translation>Lauf %1</translation>
    </message>
    <message>
        <source>Discovery run %1 has no gestures for this utterance: it was not tracked, or too short, when the run was made.</source>
        <translation>Entdeckungslauf %1 hat keine Gesten für diese Äußerung: Sie war nicht verfolgt oder zu kurz, als der Lauf erstellt wurde.</translation>
    </message>
</context>
<context>
    <name>dv::TrackExportDialog</name>
    <message>
        <source>This utterance (%1)</source>
        <translation>Diese Äußerung (%1)</translation>
    </message>
    <message>
        <source>Every tracked utterance</source>
        <translation>Alle verfolgten Äußerungen</translation>
    </message>
    <message>
        <source>Export Track</source>
        <translation>Spur exportieren</translation>
    </message>
    <message>
        <source>CSV: frame, time, flags, residual, 34 points, c</source>
        <translation>CSV: Bild, Zeit, Markierungen, Residuum, 34 Punkte, c</translation>
    </message>
    <message>
        <source>.pts files, one per frame (iBUG style)</source>
        <translation>.pts-Dateien, eine pro Bild (iBUG-Stil)</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>Format:</translation>
    </message>
    <message>
        <source>Utterances:</source>
        <translation>Äußerungen:</translation>
    </message>
    <message>
        <source>Write to:</source>
        <translation>Schreiben nach:</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>Export Track as CSV</source>
        <translation>Spur als CSV exportieren</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>Folder for the .pts files</source>
        <translation>Ordner für die .pts-Dateien</translation>
    </message>
    <message>
        <source>Say where to write the track.</source>
        <translation>Geben Sie an, wohin die Spur geschrieben werden soll.</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n tracked frame(s) of %1 utterance(s) to %2</source>
        <translation>
            <numerusform>%n verfolgtes Bild von %1 Äußerung(en) nach %2 geschrieben</numerusform>
            <numerusform>%n verfolgte Bilder von %1 Äußerung(en) nach %2 geschrieben</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>dv::TrajectoryPlot</name>
    <message>
        <source>No trajectory yet</source>
        <translation>Noch keine Trajektorie</translation>
    </message>
</context>
<context>
    <name>dv::UtteranceTableModel</name>
    <message>
        <source>Video: %1</source>
        <translation>Video: %1</translation>
    </message>
    <message>
        <source>Audio: %1</source>
        <translation>Audio: %1</translation>
    </message>
    <message>
        <source>Synthetic: made by the sample-corpus generator</source>
        <translation>Synthetisch: vom Beispielkorpus-Generator erzeugt</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>no video</source>
        <translation>kein Video</translation>
    </message>
    <message>
        <source>no labels</source>
        <translation>keine Etiketten</translation>
    </message>
    <message>
        <source>no phones tier</source>
        <translation>keine Lautebene</translation>
    </message>
    <message>
        <source>labelled (synthetic)</source>
        <translation>etikettiert (synthetisch)</translation>
    </message>
    <message>
        <source>labelled</source>
        <translation>etikettiert</translation>
    </message>
    <message>
        <source>Utterance</source>
        <translation>Äußerung</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source>Frame rate</source>
        <translation>Bildrate</translation>
    </message>
    <message>
        <source>Words</source>
        <translation>Wörter</translation>
    </message>
    <message>
        <source>Phones</source>
        <translation>Laute</translation>
    </message>
    <message>
        <source>Annotation</source>
        <translation>Annotation</translation>
    </message>
    <message>
        <source>%1 (%2 flagged)</source>
        <translation>%1 (%2 markiert)</translation>
    </message>
    <message numerus="yes">
        <source>tracked, %n frame(s) to check</source>
        <translation>
            <numerusform>verfolgt, %n Bild zu prüfen</numerusform>
            <numerusform>verfolgt, %n Bilder zu prüfen</numerusform>
        </translation>
    </message>
    <message>
        <source>tracked</source>
        <translation>verfolgt</translation>
    </message>
    <message>
        <source>annotated</source>
        <translation>annotiert</translation>
    </message>
    <message>
        <source>Annotated</source>
        <translation>Annotiert</translation>
    </message>
    <message>
        <source>Tracked</source>
        <translation>Verfolgt</translation>
    </message>
</context>
<context>
    <name>dv::VideoView</name>
    <message>
        <source>No video</source>
        <translation>Kein Video</translation>
    </message>
    <message>
        <source>frame %1  ·  %2 s</source>
        <translation>Bild %1  ·  %2 s</translation>
    </message>
</context>
<context>
    <name>dv::VisemeCharts</name>
    <message>
        <source>Choose a viseme to see the phone strings of its gestures.</source>
        <translation>Ein Visem wählen, um die Lautfolgen seiner Gesten zu sehen.</translation>
    </message>
    <message>
        <source>Phone:</source>
        <translation>Laut:</translation>
    </message>
    <message>
        <source>The phone whose occurrences are counted in each viseme (the paper&apos;s figure 6 shows /sh/ and /d/)</source>
        <translation>Der Laut, dessen Vorkommen in jedem Visem gezählt werden (Abbildung 6 des Artikels zeigt /sh/ und /d/)</translation>
    </message>
    <message>
        <source>viseme</source>
        <translation>Visem</translation>
    </message>
    <message>
        <source>gestures</source>
        <translation>Gesten</translation>
    </message>
    <message>
        <source>Click a bar to show that viseme</source>
        <translation>Einen Balken anklicken, um dieses Visem zu zeigen</translation>
    </message>
    <message>
        <source>phones spanned by a gesture</source>
        <translation>Laute, die eine Geste überspannt</translation>
    </message>
    <message>
        <source>% of gestures</source>
        <translation>% der Gesten</translation>
    </message>
    <message>
        <source>No viseme shown.</source>
        <translation>Kein Visem gezeigt.</translation>
    </message>
    <message>
        <source>(no phones)</source>
        <translation>(keine Laute)</translation>
    </message>
    <message>
        <source>%1 (%2%)</source>
        <translation>%1 (%2 %)</translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;%1&lt;/b&gt;: %n gesture(s) with %2 different phone strings</source>
        <translation>
            <numerusform>&lt;b&gt;%1&lt;/b&gt;: %n Geste mit %2 verschiedenen Lautfolgen</numerusform>
            <numerusform>&lt;b&gt;%1&lt;/b&gt;: %n Gesten mit %2 verschiedenen Lautfolgen</numerusform>
        </translation>
    </message>
    <message>
        <source>; the %1 most frequent shown</source>
        <translation>; die %1 häufigsten gezeigt</translation>
    </message>
    <message>
        <source>No viseme model.</source>
        <translation>Kein Visemmodell.</translation>
    </message>
    <message>
        <source>V%1</source>
        <translation>V%1</translation>
    </message>
    <message numerus="yes">
        <source>/%1/ is spanned by %n gesture(s), in %2 of the %3 visemes</source>
        <translation>
            <numerusform>/%1/ wird von %n Geste überspannt, in %2 der %3 Viseme</numerusform>
            <numerusform>/%1/ wird von %n Gesten überspannt, in %2 der %3 Viseme</numerusform>
        </translation>
    </message>
    <message>
        <source>; most of them in %1 (%2%)</source>
        <translation>; die meisten in %1 (%2 %)</translation>
    </message>
    <message>
        <source>A phone spread over many visemes looks different in different contexts (§4.5).</source>
        <translation>Ein über viele Viseme verteilter Laut sieht in verschiedenen Kontexten verschieden aus (§4.5).</translation>
    </message>
    <message>
        <source>%1+</source>
        <translation>%1+</translation>
    </message>
    <message>
        <source>%1% of the %2 gestures span two or more phones (the paper: over 90%). Highlighted: two or more.</source>
        <translation>%1 % der %2 Gesten überspannen zwei oder mehr Laute (im Artikel: über 90 %). Hervorgehoben: zwei oder mehr.</translation>
    </message>
</context>
<context>
    <name>dv::VisemeGrid</name>
    <message>
        <source>no picture</source>
        <translation>kein Bild</translation>
    </message>
    <message>
        <source>No visemes</source>
        <translation>Keine Viseme</translation>
    </message>
</context>
<context>
    <name>dv::VisemesEditor</name>
    <message>
        <source>Visemes</source>
        <translation>Viseme</translation>
    </message>
    <message>
        <source>&amp;Discover Visemes</source>
        <translation>Viseme &amp;entdecken</translation>
    </message>
    <message>
        <source>&amp;Cluster</source>
        <translation>&amp;Gruppieren</translation>
    </message>
    <message>
        <source>&amp;Rename</source>
        <translation>&amp;Umbenennen</translation>
    </message>
    <message>
        <source>&amp;Play Member</source>
        <translation>Mitglied &amp;abspielen</translation>
    </message>
    <message>
        <source>With context</source>
        <translation>Mit Kontext</translation>
    </message>
    <message>
        <source>&amp;Move</source>
        <translation>&amp;Verschieben</translation>
    </message>
    <message>
        <source>Model version: </source>
        <translation>Modellversion: </translation>
    </message>
    <message>
        <source>The viseme model in use; choosing another is an undoable step</source>
        <translation>Das verwendete Visemmodell; ein anderes zu wählen lässt sich rückgängig machen</translation>
    </message>
    <message>
        <source>Choose Viseme Model Version %1</source>
        <translation>Visemmodell-Version %1 wählen</translation>
    </message>
    <message>
        <source>Merge</source>
        <translation>Zusammenführen</translation>
    </message>
    <message>
        <source>Merge the two selected visemes into the one with the lower number (Ctrl+click selects a second viseme)</source>
        <translation>Die zwei gewählten Viseme im Visem mit der kleineren Nummer zusammenführen (Strg+Klick wählt ein zweites Visem)</translation>
    </message>
    <message>
        <source>Split</source>
        <translation>Teilen</translation>
    </message>
    <message>
        <source>Split the selected viseme in two by re-clustering its gestures (2-means)</source>
        <translation>Das gewählte Visem in zwei teilen, indem seine Gesten neu gruppiert werden (2-Means)</translation>
    </message>
    <message>
        <source>Discovery</source>
        <translation>Entdeckung</translation>
    </message>
    <message>
        <source>The sweep&apos;s smallest number of visemes (the paper: 40)</source>
        <translation>Die kleinste Zahl der Viseme im Durchlauf (im Artikel: 40)</translation>
    </message>
    <message>
        <source>The step of k (the paper: 5)</source>
        <translation>Die Schrittweite von k (im Artikel: 5)</translation>
    </message>
    <message>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <source>in steps of</source>
        <translation>in Schritten von</translation>
    </message>
    <message>
        <source>Sweep k from:</source>
        <translation>k durchlaufen von:</translation>
    </message>
    <message>
        <source>kNN graph + METIS (the paper&apos;s graph method)</source>
        <translation>kNN-Graph + METIS (die Graphmethode des Artikels)</translation>
    </message>
    <message>
        <source>k-means++ (baseline)</source>
        <translation>k-means++ (Vergleichsverfahren)</translation>
    </message>
    <message>
        <source>Clustering:</source>
        <translation>Gruppierung:</translation>
    </message>
    <message>
        <source>Segment, compute the super-features, sweep k and cluster at the knee, in the background (as &apos;dvtool discover&apos;)</source>
        <translation>Segmentieren, die Super-Merkmale berechnen, k durchlaufen und am Knie gruppieren, im Hintergrund (wie »dvtool discover«)</translation>
    </message>
    <message>
        <source>Number of visemes (figure 5)</source>
        <translation>Zahl der Viseme (Abbildung 5)</translation>
    </message>
    <message>
        <source>Cluster into</source>
        <translation>Gruppieren in</translation>
    </message>
    <message>
        <source>Any number of visemes, also one the sweep did not measure</source>
        <translation>Jede Zahl von Visemen, auch eine, die der Durchlauf nicht gemessen hat</translation>
    </message>
    <message>
        <source>visemes</source>
        <translation>Viseme</translation>
    </message>
    <message>
        <source>Visemes: each one&apos;s median gesture</source>
        <translation>Viseme: die Mediangeste jedes einzelnen</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Name:</translation>
    </message>
    <message>
        <source>a name for this viseme</source>
        <translation>ein Name für dieses Visem</translation>
    </message>
    <message>
        <source>Utterance</source>
        <translation>Äußerung</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Länge</translation>
    </message>
    <message>
        <source>Phones</source>
        <translation>Laute</translation>
    </message>
    <message>
        <source>The gestures of the viseme; the median gesture in bold. Double-click plays one.</source>
        <translation>Die Gesten des Visems; die Mediangeste fett. Doppelklick spielt eine ab.</translation>
    </message>
    <message>
        <source>Play the selected gesture from its own video</source>
        <translation>Die gewählte Geste aus ihrem eigenen Video abspielen</translation>
    </message>
    <message>
        <source>Move to:</source>
        <translation>Verschieben nach:</translation>
    </message>
    <message>
        <source>The viseme the selected gesture goes to</source>
        <translation>Das Visem, in das die gewählte Geste kommt</translation>
    </message>
    <message>
        <source>Move the selected gesture to that viseme</source>
        <translation>Die gewählte Geste in dieses Visem verschieben</translation>
    </message>
    <message>
        <source>Members</source>
        <translation>Mitglieder</translation>
    </message>
    <message>
        <source>Phone Strings</source>
        <translation>Lautfolgen</translation>
    </message>
    <message>
        <source>The phone strings the viseme&apos;s gestures span, with their counts</source>
        <translation>Die Lautfolgen, die die Gesten des Visems überspannen, mit ihrer Anzahl</translation>
    </message>
    <message>
        <source>Spread (fig. 6)</source>
        <translation>Verteilung (Abb. 6)</translation>
    </message>
    <message>
        <source>One phone&apos;s spread over the visemes, like the paper&apos;s figure 6</source>
        <translation>Die Verteilung eines Lauts über die Viseme, wie Abbildung 6 des Artikels</translation>
    </message>
    <message>
        <source>Span (fig. 7)</source>
        <translation>Umfang (Abb. 7)</translation>
    </message>
    <message>
        <source>How many phones a gesture spans, like the paper&apos;s figure 7</source>
        <translation>Wie viele Laute eine Geste überspannt, wie Abbildung 7 des Artikels</translation>
    </message>
    <message>
        <source>Choose a member to see it</source>
        <translation>Ein Mitglied wählen, um es zu sehen</translation>
    </message>
    <message>
        <source>V%1</source>
        <translation>V%1</translation>
    </message>
    <message>
        <source>%1 “%2”</source>
        <translation>%1 »%2«</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n visemes by %2, discovery run %3</source>
        <translation>
            <numerusform>%1: %n Visem durch %2, Entdeckungslauf %3</numerusform>
            <numerusform>%1: %n Viseme durch %2, Entdeckungslauf %3</numerusform>
        </translation>
    </message>
    <message>
        <source>No project is open.</source>
        <translation>Kein Projekt ist geöffnet.</translation>
    </message>
    <message>
        <source>&lt;b&gt;The current viseme model cannot be used.&lt;/b&gt; %1&lt;br&gt;Choose another version in the toolbar, or discover the visemes again.</source>
        <translation>&lt;b&gt;Das aktuelle Visemmodell ist nicht verwendbar.&lt;/b&gt; %1&lt;br&gt;Eine andere Version in der Werkzeugleiste wählen oder die Viseme neu entdecken.</translation>
    </message>
    <message>
        <source>&lt;b&gt;No viseme model version is current.&lt;/b&gt; Choose one in the toolbar, or discover the visemes again.</source>
        <translation>&lt;b&gt;Keine Version des Visemmodells ist aktuell.&lt;/b&gt; Eine in der Werkzeugleiste wählen oder die Viseme neu entdecken.</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;This project has no dynamic visemes yet.&lt;/b&gt;&lt;/p&gt;&lt;p&gt;Discovery cuts every tracked utterance into visual gestures at the minima of the speed of its AAM parameters (§4.2), trains a background HMM and computes each gesture&apos;s super-feature (§4.3), sweeps the number of visemes k, and clusters the gestures at the knee of the sweep (§4.4). It runs in the background and can be cancelled; on the command line it is &lt;tt&gt;dvtool discover PROJECT&lt;/tt&gt;.&lt;/p&gt;&lt;p&gt;The utterances must be tracked first: build an appearance model in the Model editor and track in the Landmarks editor.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Dieses Projekt hat noch keine dynamischen Viseme.&lt;/b&gt;&lt;/p&gt;&lt;p&gt;Die Entdeckung schneidet jede verfolgte Äußerung an den Minima der Geschwindigkeit ihrer AAM-Parameter in visuelle Gesten (§4.2), trainiert ein Hintergrund-HMM und berechnet das Super-Merkmal jeder Geste (§4.3), durchläuft die Zahl der Viseme k und gruppiert die Gesten am Knie des Durchlaufs (§4.4). Sie läuft im Hintergrund und lässt sich abbrechen; auf der Kommandozeile ist sie &lt;tt&gt;dvtool discover PROJEKT&lt;/tt&gt;.&lt;/p&gt;&lt;p&gt;Die Äußerungen müssen zuerst verfolgt sein: ein Erscheinungsmodell im Modell-Editor bauen und im Landmarken-Editor verfolgen.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>No sweep of k is stored for this discovery run. Run &apos;dvtool cluster PROJECT --sweep 40:600:5&apos;, or discover again, to see the knee.</source>
        <translation>Für diesen Entdeckungslauf ist kein Durchlauf von k gespeichert. »dvtool cluster PROJEKT --sweep 40:600:5« ausführen oder neu entdecken, um das Knie zu sehen.</translation>
    </message>
    <message>
        <source>Current model: k = %1 by %2.</source>
        <translation>Aktuelles Modell: k = %1 durch %2.</translation>
    </message>
    <message numerus="yes">
        <source>%n gesture(s)</source>
        <translation>
            <numerusform>%n Geste</numerusform>
            <numerusform>%n Gesten</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n visemes of %1 gestures.</source>
        <translation>
            <numerusform>%n Visem aus %1 Gesten.</numerusform>
            <numerusform>%n Viseme aus %1 Gesten.</numerusform>
        </translation>
    </message>
    <message>
        <source>Click one to see its members; Ctrl+click a second to merge them.</source>
        <translation>Eines anklicken, um seine Mitglieder zu sehen; Strg+Klick auf ein zweites, um sie zusammenzuführen.</translation>
    </message>
    <message>
        <source>Choose a viseme in the grid.</source>
        <translation>Ein Visem im Raster wählen.</translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;%1&lt;/b&gt;: %n gesture(s)</source>
        <translation>
            <numerusform>&lt;b&gt;%1&lt;/b&gt;: %n Geste</numerusform>
            <numerusform>&lt;b&gt;%1&lt;/b&gt;: %n Gesten</numerusform>
        </translation>
    </message>
    <message>
        <source>, %1 ± %2 frames (%3 to %4, median %5)</source>
        <translation>, %1 ± %2 Bilder (%3 bis %4, Median %5)</translation>
    </message>
    <message>
        <source>%1 %2%</source>
        <translation>%1 %2 %</translation>
    </message>
    <message>
        <source>Pr(phone | viseme): %1</source>
        <translation>Pr(Laut | Visem): %1</translation>
    </message>
    <message>
        <source>%1–%2</source>
        <translation>%1–%2</translation>
    </message>
    <message>
        <source>The median gesture: the viseme&apos;s thumbnail</source>
        <translation>Die Mediangeste: das Vorschaubild des Visems</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>The utterance %1 is no longer in the project</source>
        <translation>Die Äußerung %1 ist nicht mehr im Projekt</translation>
    </message>
    <message>
        <source>%1 has no video</source>
        <translation>%1 hat kein Video</translation>
    </message>
    <message numerus="yes">
        <source>Clustering the gestures into %n visemes...</source>
        <translation>
            <numerusform>Die Gesten werden in %n Visem gruppiert …</numerusform>
            <numerusform>Die Gesten werden in %n Viseme gruppiert …</numerusform>
        </translation>
    </message>
    <message>
        <source>Clustering was cancelled; nothing was stored.</source>
        <translation>Die Gruppierung wurde abgebrochen; nichts wurde gespeichert.</translation>
    </message>
    <message numerus="yes">
        <source>Clustered into %n visemes: model version %1, now the current one.</source>
        <translation>
            <numerusform>In %n Visem gruppiert: Modellversion %1, jetzt die aktuelle.</numerusform>
            <numerusform>In %n Viseme gruppiert: Modellversion %1, jetzt die aktuelle.</numerusform>
        </translation>
    </message>
    <message>
        <source>Discovering the visemes...</source>
        <translation>Die Viseme werden entdeckt …</translation>
    </message>
    <message>
        <source>Discovery was cancelled; the steps it finished are kept, the rest was not stored.</source>
        <translation>Die Entdeckung wurde abgebrochen; ihre fertigen Schritte bleiben, der Rest wurde nicht gespeichert.</translation>
    </message>
    <message>
        <source>Discover Visemes</source>
        <translation>Viseme entdecken</translation>
    </message>
    <message numerus="yes">
        <source>Discovered %1 gestures and clustered them into %n visemes at the knee.</source>
        <translation>
            <numerusform>%1 Gesten entdeckt und am Knie in %n Visem gruppiert.</numerusform>
            <numerusform>%1 Gesten entdeckt und am Knie in %n Viseme gruppiert.</numerusform>
        </translation>
    </message>
    <message>
        <source>Play a moment of the utterance before and after the gesture too</source>
        <translation>Auch einen Augenblick der Äußerung vor und nach der Geste abspielen</translation>
    </message>
    <message numerus="yes">
        <source>(%n empty, not shown.)</source>
        <translation>
            <numerusform>(%n leer, nicht gezeigt.)</numerusform>
            <numerusform>(%n leer, nicht gezeigt.)</numerusform>
        </translation>
    </message>
    <message>
        <source>The sweep&apos;s largest number of visemes (the paper: 600). The default range ends where visemes would hold 4 gestures on average; a range you type ends below the number of gestures</source>
        <translation>Die größte Zahl der Viseme im Durchlauf (im Artikel: 600). Der vorgegebene Bereich endet, wo ein Visem im Mittel 4 Gesten hätte; ein eingegebener Bereich endet unter der Zahl der Gesten</translation>
    </message>
    <message>
        <source>The sweep&apos;s knee: k = %1 (Kneedle on Dm, or on Dn when Dm has none).</source>
        <translation>Das Knie des Durchlaufs: k = %1 (Kneedle auf Dm, oder auf Dn, wenn Dm keines hat).</translation>
    </message>
</context>
<context>
    <name>dv::VisemesFacet</name>
    <message>
        <source>The appearance model %1 cannot draw the visemes: %2</source>
        <translation>Das Erscheinungsmodell %1 kann die Viseme nicht zeichnen: %2</translation>
    </message>
</context>
<context>
    <name>dvtool</name>
    <message>
        <source>Try &apos;dvtool %1 --help&apos; for more information.</source>
        <translation>Mehr Informationen mit »dvtool %1 --help«.</translation>
    </message>
    <message>
        <source>--%1 needs a number, not &apos;%2&apos;</source>
        <translation>--%1 erwartet eine Zahl, nicht »%2«</translation>
    </message>
    <message>
        <source>Show this help and exit</source>
        <translation>Diese Hilfe anzeigen und beenden</translation>
    </message>
    <message>
        <source>Usage: dvtool COMMAND [OPTIONS] [ARGUMENTS]</source>
        <translation>Aufruf: dvtool COMMAND [OPTIONS] [ARGUMENTS]</translation>
    </message>
    <message>
        <source>The command line of DV Studio: create and inspect projects, import videos and phone labels, and export labels, the same steps the studio runs.</source>
        <translation>Die Befehlszeile von DV Studio: Projekte anlegen und untersuchen, Videos und Lautetiketten importieren und Etiketten exportieren – dieselben Schritte, die das Studio ausführt.</translation>
    </message>
    <message>
        <source>Commands:</source>
        <translation>Befehle:</translation>
    </message>
    <message>
        <source>Options:</source>
        <translation>Optionen:</translation>
    </message>
    <message>
        <source>Show the version and exit</source>
        <translation>Die Version anzeigen und beenden</translation>
    </message>
    <message>
        <source>Run &apos;dvtool COMMAND --help&apos; for the options of a command.</source>
        <translation>Die Optionen eines Befehls zeigt »dvtool COMMAND --help«.</translation>
    </message>
    <message>
        <source>Usage: dvtool %1 [OPTIONS] %2</source>
        <translation>Aufruf: dvtool %1 [OPTIONS] %2</translation>
    </message>
    <message>
        <source>dvtool: no command &apos;%1&apos;</source>
        <translation>dvtool: unbekannter Befehl »%1«</translation>
    </message>
    <message>
        <source>dvtool: unknown option &apos;%1&apos;</source>
        <translation>dvtool: unbekannte Option »%1«</translation>
    </message>
    <message>
        <source>Try &apos;dvtool --help&apos; for the list of commands.</source>
        <translation>Liste der Befehle mit »dvtool --help«.</translation>
    </message>
    <message>
        <source>unknown option &apos;%1&apos;</source>
        <translation>unbekannte Option »%1«</translation>
    </message>
    <message>
        <source>--%1 takes no value</source>
        <translation>--%1 nimmt keinen Wert an</translation>
    </message>
    <message>
        <source>--%1 needs a value (%2)</source>
        <translation>--%1 erwartet einen Wert (%2)</translation>
    </message>
    <message>
        <source>an argument</source>
        <translation>ein Argument</translation>
    </message>
    <message>
        <source>missing %1</source>
        <translation>%1 fehlt</translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation>unerwartetes Argument »%1«</translation>
    </message>
    <message>
        <source>--out FILE is required</source>
        <translation>--out FILE ist erforderlich</translation>
    </message>
    <message>
        <source>cannot tell the format from &apos;%1&apos;; give --format</source>
        <translation>Format von »%1« nicht erkennbar; --format angeben</translation>
    </message>
    <message>
        <source>unknown format &apos;%1&apos; (known: %2)</source>
        <translation>unbekanntes Format »%1« (bekannt: %2)</translation>
    </message>
    <message>
        <source>%1 has no utterance &apos;%2&apos; (it has: %3)</source>
        <translation>%1 hat keine Äußerung »%2« (vorhanden: %3)</translation>
    </message>
    <message>
        <source>utterance &apos;%1&apos; has no tiers to export</source>
        <translation>Äußerung »%1« hat keine Ebenen zum Exportieren</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>%1 geschrieben</translation>
    </message>
    <message>
        <source>read, write</source>
        <translation>lesen, schreiben</translation>
    </message>
    <message>
        <source>read</source>
        <translation>lesen</translation>
    </message>
    <message>
        <source>write</source>
        <translation>schreiben</translation>
    </message>
    <message>
        <source> (plugin)</source>
        <translation> (Plugin)</translation>
    </message>
    <message>
        <source>Plugin folders:</source>
        <translation>Plugin-Ordner:</translation>
    </message>
    <message>
        <source>No plugins found.</source>
        <translation>Keine Plugins gefunden.</translation>
    </message>
    <message>
        <source>loaded   %1 %2 (%3)</source>
        <translation>geladen   %1 %2 (%3)</translation>
    </message>
    <message>
        <source>refused  %1: %2</source>
        <translation>abgelehnt %1: %2</translation>
    </message>
    <message>
        <source>Export the labels of an utterance</source>
        <translation>Die Etiketten einer Äußerung exportieren</translation>
    </message>
    <message>
        <source>Writes the tiers of UTTERANCE to FILE. TextGrid and ELAN files take every tier; the other formats hold one tier, the phones tier unless --tier says otherwise (the words tier for .wrd and .align). The file is replaced only once it has been written completely.</source>
        <translation>Schreibt die Ebenen von UTTERANCE nach FILE. TextGrid- und ELAN-Dateien nehmen alle Ebenen auf; die anderen Formate fassen eine Ebene, die Lautebene, sofern --tier nichts anderes angibt (die Wortebene bei .wrd und .align). Die Datei wird erst ersetzt, wenn sie vollständig geschrieben ist.</translation>
    </message>
    <message>
        <source>The file to write (required)</source>
        <translation>Die zu schreibende Datei (erforderlich)</translation>
    </message>
    <message>
        <source>The tier to write, for one-tier formats</source>
        <translation>Die zu schreibende Ebene bei Formaten mit einer Ebene</translation>
    </message>
    <message>
        <source>List the label formats this installation reads and writes</source>
        <translation>Die Etikettenformate auflisten, die diese Installation liest und schreibt</translation>
    </message>
    <message>
        <source>Lists the label formats built in and those added by plugins.</source>
        <translation>Listet die eingebauten und die von Plugins hinzugefügten Etikettenformate auf.</translation>
    </message>
    <message>
        <source>List the plugins found, and why any were refused</source>
        <translation>Die gefundenen Plugins auflisten und warum welche abgelehnt wurden</translation>
    </message>
    <message>
        <source>Lists the plugin folders searched (DV_PLUGIN_PATH first, then the installation&apos;s) and each plugin found. Exits with status 1 when a plugin was refused.</source>
        <translation>Listet die durchsuchten Plugin-Ordner (zuerst DV_PLUGIN_PATH, dann die der Installation) und jedes gefundene Plugin auf. Endet mit Status 1, wenn ein Plugin abgelehnt wurde.</translation>
    </message>
    <message>
        <source>Created %1</source>
        <translation>%1 angelegt</translation>
    </message>
    <message>
        <source>%1: no videos or label files to import</source>
        <translation>%1: keine Videos oder Etikettendateien zum Importieren</translation>
    </message>
    <message>
        <source>give either one folder or the files of one utterance, not both</source>
        <translation>entweder einen Ordner oder die Dateien einer Äußerung angeben, nicht beides</translation>
    </message>
    <message>
        <source>--name applies to the import of one utterance, not a folder</source>
        <translation>--name gilt für den Import einer Äußerung, nicht eines Ordners</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message numerus="yes">
        <source>%1: imported %n utterance(s)</source>
        <translation>
            <numerusform>%1: %n Äußerung importiert</numerusform>
            <numerusform>%1: %n Äußerungen importiert</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, replaced %n</source>
        <translation>
            <numerusform>, %n ersetzt</numerusform>
            <numerusform>, %n ersetzt</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, skipped %n already present (use --replace to re-import)</source>
        <translation>
            <numerusform>, %n bereits vorhandene übersprungen (mit --replace erneut importieren)</numerusform>
            <numerusform>, %n bereits vorhandene übersprungen (mit --replace erneut importieren)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n failed</source>
        <translation>
            <numerusform>, %n fehlgeschlagen</numerusform>
            <numerusform>, %n fehlgeschlagen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>interrupted; the %n utterance(s) imported before are kept</source>
        <translation>
            <numerusform>unterbrochen; die %n zuvor importierte Äußerung bleibt erhalten</numerusform>
            <numerusform>unterbrochen; die %n zuvor importierten Äußerungen bleiben erhalten</numerusform>
        </translation>
    </message>
    <message>
        <source>name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>frames</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source>fps</source>
        <translation>fps</translation>
    </message>
    <message>
        <source>phones</source>
        <translation>Laute</translation>
    </message>
    <message>
        <source>Create an empty project</source>
        <translation>Ein leeres Projekt anlegen</translation>
    </message>
    <message>
        <source>Creates the project file PROJECT (conventionally ending in .dvproj). A project is one SQLite file that refers to media by paths relative to itself and holds labels, landmarks, models and results.</source>
        <translation>Legt die Projektdatei PROJECT an (üblicherweise mit der Endung .dvproj). Ein Projekt ist eine einzige SQLite-Datei, die über Pfade relativ zu sich selbst auf Medien verweist und Etiketten, Landmarken, Modelle und Ergebnisse enthält.</translation>
    </message>
    <message>
        <source>Replace PROJECT if it is already a project</source>
        <translation>PROJECT ersetzen, wenn es bereits ein Projekt ist</translation>
    </message>
    <message>
        <source>Import videos, audio and phone labels into a project</source>
        <translation>Videos, Audio und Lautetiketten in ein Projekt importieren</translation>
    </message>
    <message>
        <source>Name of the utterance (one utterance only)</source>
        <translation>Name der Äußerung (nur bei einer einzelnen Äußerung)</translation>
    </message>
    <message>
        <source>Re-import utterances that are already in the project</source>
        <translation>Äußerungen erneut importieren, die bereits im Projekt sind</translation>
    </message>
    <message>
        <source>Fail for a video that has no label file</source>
        <translation>Mit Fehler abbrechen, wenn ein Video keine Etikettendatei hat</translation>
    </message>
    <message>
        <source>Sample rate of TIMIT .phn/.wrd offsets (default 16000)</source>
        <translation>Abtastrate der Offsets in TIMIT .phn/.wrd (Standard: 16000)</translation>
    </message>
    <message>
        <source>Print a project&apos;s summary</source>
        <translation>Eine Übersicht über ein Projekt ausgeben</translation>
    </message>
    <message>
        <source>Prints what PROJECT holds: utterances, duration, frames and frame rates, words and phones. Opens the project read-only, so it works while the studio has it open.</source>
        <translation>Gibt aus, was PROJECT enthält: Äußerungen, Dauer, Bilder und Bildraten, Wörter und Laute. Öffnet das Projekt nur lesend und funktioniert daher auch, während das Studio es geöffnet hat.</translation>
    </message>
    <message>
        <source>Print JSON, with every utterance</source>
        <translation>JSON ausgeben, mit allen Äußerungen</translation>
    </message>
    <message>
        <source>List the utterances too</source>
        <translation>Auch die Äußerungen auflisten</translation>
    </message>
    <message>
        <source>warning: --%1 applies only with --from-sample</source>
        <translation>Warnung: --%1 gilt nur zusammen mit --from-sample</translation>
    </message>
    <message>
        <source>--sentences needs a positive whole number, not &apos;%1&apos;</source>
        <translation>--sentences erwartet eine positive ganze Zahl, nicht »%1«</translation>
    </message>
    <message>
        <source>--seed needs a whole number, not &apos;%1&apos;</source>
        <translation>--seed erwartet eine ganze Zahl, nicht »%1«</translation>
    </message>
    <message>
        <source>--size needs WIDTHxHEIGHT, e.g. 320x240, not &apos;%1&apos;</source>
        <translation>--size erwartet WIDTHxHEIGHT, z. B. 320x240, nicht »%1«</translation>
    </message>
    <message>
        <source>--speech is auto, festival or shipped, not &apos;%1&apos;</source>
        <translation>--speech ist auto, festival oder shipped, nicht »%1«</translation>
    </message>
    <message>
        <source>--threads needs a positive whole number</source>
        <translation>--threads erwartet eine positive ganze Zahl</translation>
    </message>
    <message>
        <source>How many utterances (default 20)</source>
        <translation>Anzahl der Äußerungen (Standard: 20)</translation>
    </message>
    <message>
        <source>Seed of every random choice (default 1)</source>
        <translation>Startwert für alle Zufallsentscheidungen (Standard: 1)</translation>
    </message>
    <message>
        <source>Frame size in pixels (default 320x240)</source>
        <translation>Bildgröße in Pixeln (Standard: 320x240)</translation>
    </message>
    <message>
        <source>Skip rendering and audio: labels and ground truth only (fast; for scale tests)</source>
        <translation>Rendern und Audio überspringen: nur Etiketten und Referenzdaten (schnell; für Skalierungstests)</translation>
    </message>
    <message>
        <source>Who speaks: Festival when installed (auto), Festival or fail, or the shipped labels without audio</source>
        <translation>Wer spricht: Festival, sofern installiert (auto), nur Festival (sonst Fehler) oder die mitgelieferten Etiketten ohne Audio</translation>
    </message>
    <message>
        <source>Worker threads (default: one per core)</source>
        <translation>Arbeitsthreads (Standard: einer pro Kern)</translation>
    </message>
    <message>
        <source>the sample corpus was made in %1 but not all of it was imported</source>
        <translation>das Beispielkorpus wurde in %1 erzeugt, aber nicht vollständig importiert</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n synthetic utterance(s) from %1</source>
        <translation>
            <numerusform>%n synthetische Äußerung aus %1 importiert</numerusform>
            <numerusform>%n synthetische Äußerungen aus %1 importiert</numerusform>
        </translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>unterbrochen</translation>
    </message>
    <message>
        <source>Fill the project with the synthetic sample corpus, made in PROJECT-sample/ beside it</source>
        <translation>Das Projekt mit dem synthetischen Beispielkorpus füllen, das daneben in PROJECT-sample/ erzeugt wird</translation>
    </message>
    <message>
        <source>--out DIR is required</source>
        <translation>--out DIR ist erforderlich</translation>
    </message>
    <message numerus="yes">
        <source>Made %n synthetic utterance(s), %1 s, %2 frames, in %3</source>
        <translation>
            <numerusform>%n synthetische Äußerung, %1 s, %2 Bilder, in %3 erzeugt</numerusform>
            <numerusform>%n synthetische Äußerungen, %1 s, %2 Bilder, in %3 erzeugt</numerusform>
        </translation>
    </message>
    <message>
        <source>interrupted; the utterances finished so far are in %1</source>
        <translation>unterbrochen; die bisher fertiggestellten Äußerungen liegen in %1</translation>
    </message>
    <message>
        <source>--out FILE.png is required</source>
        <translation>--out FILE.png ist erforderlich</translation>
    </message>
    <message>
        <source>%1: cannot be written</source>
        <translation>%1: kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>Wrote %1 (%2x%3); the faces are synthetic</source>
        <translation>%1 geschrieben (%2x%3); die Gesichter sind synthetisch</translation>
    </message>
    <message numerus="yes">
        <source>Wrote the phones of %n sentence(s) to %1</source>
        <translation>
            <numerusform>Laute von %n Satz nach %1 geschrieben</numerusform>
            <numerusform>Laute von %n Sätzen nach %1 geschrieben</numerusform>
        </translation>
    </message>
    <message>
        <source>The folder to write (required)</source>
        <translation>Der zu schreibende Ordner (erforderlich)</translation>
    </message>
    <message>
        <source>Make the synthetic sample corpus (video, audio, labels, ground truth)</source>
        <translation>Das synthetische Beispielkorpus erzeugen (Video, Audio, Etiketten, Referenzdaten)</translation>
    </message>
    <message>
        <source>Makes a synthetic corpus of a talking mouth with full ground truth: for each utterance a frontal lower-face video at 30000/1001 fps, Festival&apos;s speech, a TextGrid with words and phones, and the 34 landmarks and articulatory parameters of every frame. The sentences are the Harvard sentences. The same seed always makes the same corpus. Nothing in it is a recording of a person.</source>
        <translation>Erzeugt ein synthetisches Korpus eines sprechenden Mundes mit vollständigen Referenzdaten: für jede Äußerung ein frontales Video der unteren Gesichtshälfte mit 30000/1001 fps, die von Festival erzeugte Sprache, ein TextGrid mit Wörtern und Lauten sowie die 34 Landmarken und artikulatorischen Parameter jedes Bildes. Die Sätze sind die Harvard-Sätze. Derselbe Startwert erzeugt immer dasselbe Korpus. Nichts darin ist die Aufnahme einer Person.</translation>
    </message>
    <message>
        <source>Comma-separated phones to show (default aa,m,uw,f: open vowel, closure, rounded vowel, f)</source>
        <translation>Die anzuzeigenden Laute, durch Kommas getrennt (Standard: aa,m,uw,f – offener Vokal, Verschluss, gerundeter Vokal, f)</translation>
    </message>
    <message>
        <source>The image to write (required)</source>
        <translation>Die zu schreibende Bilddatei (erforderlich)</translation>
    </message>
    <message>
        <source>Draw a contact sheet of sample-corpus frames</source>
        <translation>Einen Kontaktabzug aus Bildern des Beispielkorpus zeichnen</translation>
    </message>
    <message>
        <source>Renders one sample-corpus frame for each of the given phones, where the phone is most typical, with captions, into one image: a quick look at what the synthetic mouth does.</source>
        <translation>Rendert für jeden der angegebenen Laute ein Bild des Beispielkorpus an der Stelle, an der der Laut am typischsten ist, mit Beschriftungen in eine einzige Grafik: ein schneller Blick darauf, was der synthetische Mund tut.</translation>
    </message>
    <message>
        <source>Have Festival speak the built-in sentences and write their phone labels</source>
        <translation>Festival die eingebauten Sätze sprechen lassen und ihre Lautetiketten schreiben</translation>
    </message>
    <message>
        <source>Runs Festival on the built-in sentences and writes the phones and words with their times in the format of tests/data/sample/festival-phones.txt, which is how that file is made.</source>
        <translation>Lässt Festival die eingebauten Sätze sprechen und schreibt die Laute und Wörter mit ihren Zeiten im Format von tests/data/sample/festival-phones.txt; so wird diese Datei erzeugt.</translation>
    </message>
    <message>
        <source>Only the first N sentences</source>
        <translation>Nur die ersten N Sätze</translation>
    </message>
    <message>
        <source>dvtool %1: no subcommand &apos;%2&apos;</source>
        <translation>dvtool %1: unbekannter Unterbefehl »%2«</translation>
    </message>
    <message>
        <source>--%1 needs a positive whole number, not &apos;%2&apos;</source>
        <translation>--%1 erwartet eine positive ganze Zahl, nicht »%2«</translation>
    </message>
    <message numerus="yes">
        <source>Annotated %n frame(s) from the sample corpus&apos;s ground truth (standing in for a person&apos;s clicks)</source>
        <translation>
            <numerusform>%n Bild aus den Referenzdaten des Beispielkorpus annotiert (anstelle der Klicks einer Person)</numerusform>
            <numerusform>%n Bilder aus den Referenzdaten des Beispielkorpus annotiert (anstelle der Klicks einer Person)</numerusform>
        </translation>
    </message>
    <message>
        <source>give .pts files or a folder of them, or --ground-truth</source>
        <translation>.pts-Dateien, einen Ordner mit solchen Dateien oder --ground-truth angeben</translation>
    </message>
    <message>
        <source>--utterance and --frame apply to one file</source>
        <translation>--utterance und --frame gelten nur für eine einzelne Datei</translation>
    </message>
    <message>
        <source>%1: the project has no utterance &apos;%2&apos;</source>
        <translation>%1: Das Projekt hat keine Äußerung »%2«</translation>
    </message>
    <message>
        <source>%1: utterance &apos;%2&apos; has no frame %3 (it has %4)</source>
        <translation>%1: Äußerung »%2« hat kein Bild %3 (Anzahl der Bilder: %4)</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n landmark file(s)</source>
        <translation>
            <numerusform>%n Landmarkendatei importiert</numerusform>
            <numerusform>%n Landmarkendateien importiert</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: cannot be created</source>
        <translation>%1: kann nicht angelegt werden</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n landmark file(s) to %1</source>
        <translation>
            <numerusform>%n Landmarkendatei nach %1 geschrieben</numerusform>
            <numerusform>%n Landmarkendateien nach %1 geschrieben</numerusform>
        </translation>
    </message>
    <message>
        <source>--%1 needs a fraction such as 0.95 or 95, not &apos;%2&apos;</source>
        <translation>--%1 erwartet einen Anteil wie 0.95 oder 95, nicht »%2«</translation>
    </message>
    <message>
        <source>Built model %1: %2</source>
        <translation>Modell %1 erstellt: %2</translation>
    </message>
    <message>
        <source>--png DIR is required</source>
        <translation>--png DIR ist erforderlich</translation>
    </message>
    <message>
        <source>the project has no appearance model; build one with &apos;dvtool aam build&apos;</source>
        <translation>das Projekt hat kein AAM; eines mit »dvtool aam build« erstellen</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n picture(s) of the modes of model %1 to %2</source>
        <translation>
            <numerusform>%n Abbildung der Moden von Modell %1 nach %2 geschrieben</numerusform>
            <numerusform>%n Abbildungen der Moden von Modell %1 nach %2 geschrieben</numerusform>
        </translation>
    </message>
    <message>
        <source>the project has no utterance &apos;%1&apos;</source>
        <translation>das Projekt hat keine Äußerung »%1«</translation>
    </message>
    <message>
        <source>Tracked with model %1: %2</source>
        <translation>Mit Modell %1 verfolgt: %2</translation>
    </message>
    <message>
        <source>interrupted; nothing of this run was stored</source>
        <translation>unterbrochen; von diesem Lauf wurde nichts gespeichert</translation>
    </message>
    <message>
        <source>Import landmark annotations (.pts files, or the sample corpus&apos;s ground truth)</source>
        <translation>Landmarken-Annotationen importieren (.pts-Dateien oder die Referenzdaten des Beispielkorpus)</translation>
    </message>
    <message>
        <source>Imports landmark files into the project: files named UTTERANCE_FRAME.pts (as &apos;landmarks export&apos; writes them), or one file with --utterance and --frame. Files in the 34-point lips-and-jaw scheme are taken as they are; iBUG-68 files (300-W markup) are converted (the lips are points 48-67, the jaw is resampled evenly from points 1-15). With --ground-truth, frames of the synthetic sample corpus are annotated from its true landmarks instead, spread over utterances and mouth shapes.</source>
        <translation>Importiert Landmarkendateien in das Projekt: Dateien namens UTTERANCE_FRAME.pts (wie »landmarks export« sie schreibt) oder eine einzelne Datei mit --utterance und --frame. Dateien im 34-Punkte-Schema für Lippen und Kiefer werden unverändert übernommen; iBUG-68-Dateien (300-W-Markup) werden umgerechnet (die Lippen sind die Punkte 48-67, der Kiefer wird gleichmäßig aus den Punkten 1-15 neu abgetastet). Mit --ground-truth werden stattdessen Bilder des synthetischen Beispielkorpus anhand seiner exakten Landmarken annotiert, verteilt über Äußerungen und Mundformen.</translation>
    </message>
    <message>
        <source>The utterance of a single file</source>
        <translation>Die Äußerung einer einzelnen Datei</translation>
    </message>
    <message>
        <source>The frame of a single file (from 0)</source>
        <translation>Das Bild einer einzelnen Datei (ab 0 gezählt)</translation>
    </message>
    <message>
        <source>Annotate sample-corpus frames from their ground truth</source>
        <translation>Bilder des Beispielkorpus anhand ihrer Referenzdaten annotieren</translation>
    </message>
    <message>
        <source>How many frames, with --ground-truth (default 30)</source>
        <translation>Anzahl der Bilder bei --ground-truth (Standard: 30)</translation>
    </message>
    <message>
        <source>Export landmark annotations as .pts files</source>
        <translation>Landmarken-Annotationen als .pts-Dateien exportieren</translation>
    </message>
    <message>
        <source>Writes every landmark annotation of the project (or of one utterance) to DIR as UTTERANCE_FRAME.pts in the 34-point scheme.</source>
        <translation>Schreibt jede Landmarken-Annotation des Projekts (oder einer Äußerung) als UTTERANCE_FRAME.pts im 34-Punkte-Schema nach DIR.</translation>
    </message>
    <message>
        <source>Only this utterance</source>
        <translation>Nur diese Äußerung</translation>
    </message>
    <message>
        <source>Suggest frames to annotate</source>
        <translation>Bilder zum Annotieren vorschlagen</translation>
    </message>
    <message>
        <source>Lists frames worth annotating by hand, spread over the utterances and over the mouth&apos;s appearance, one &apos;UTTERANCE FRAME&apos; per line.</source>
        <translation>Listet Bilder auf, deren Annotation von Hand sich lohnt, verteilt über die Äußerungen und über die Erscheinung des Mundes, je Zeile ein »UTTERANCE FRAME«.</translation>
    </message>
    <message>
        <source>How many (default 20)</source>
        <translation>Anzahl (Standard: 20)</translation>
    </message>
    <message>
        <source>Shape variance to keep (default 0.95)</source>
        <translation>Zu behaltender Anteil der Formvarianz (Standard: 0.95)</translation>
    </message>
    <message>
        <source>Appearance variance to keep per segment (default 0.95)</source>
        <translation>Zu behaltender Anteil der Erscheinungsvarianz je Segment (Standard: 0.95)</translation>
    </message>
    <message>
        <source>Dimension of c (default 20)</source>
        <translation>Dimension von c (Standard: 20)</translation>
    </message>
    <message>
        <source>Resolution levels for fitting (default 2)</source>
        <translation>Auflösungsstufen für die Anpassung (Standard: 2)</translation>
    </message>
    <message>
        <source>Draw pictures of the model&apos;s modes</source>
        <translation>Abbildungen der Moden des Modells zeichnen</translation>
    </message>
    <message>
        <source>Writes one picture per mode (shape, inner-mouth appearance, face appearance, combined) of the newest model: the mode at minus two standard deviations, the mean, and plus two.</source>
        <translation>Schreibt je Mode des neuesten Modells (Form, Erscheinung des Mundinneren, Erscheinung des Gesichts, kombiniert) eine Abbildung: die Mode bei minus zwei Standardabweichungen, den Mittelwert und bei plus zwei.</translation>
    </message>
    <message>
        <source>How many modes of each kind (default 3)</source>
        <translation>Anzahl der Moden je Art (Standard: 3)</translation>
    </message>
    <message>
        <source>Track utterances with the appearance model</source>
        <translation>Äußerungen mit dem AAM verfolgen</translation>
    </message>
    <message>
        <source>annotated</source>
        <translation>annotiert</translation>
    </message>
    <message>
        <source>tracked</source>
        <translation>verfolgt</translation>
    </message>
    <message>
        <source>flagged</source>
        <translation>markiert</translation>
    </message>
    <message>
        <source>%1: the file name does not give the utterance and frame (UTTERANCE_FRAME.pts); give --utterance and --frame</source>
        <translation>%1: Der Dateiname nennt Äußerung und Bild nicht (UTTERANCE_FRAME.pts); --utterance und --frame angeben</translation>
    </message>
    <message>
        <source>Width in pixels of the mean-shape mesh the appearance is sampled on (default 120)</source>
        <translation>Breite des Netzes der mittleren Form in Pixeln, auf dem die Erscheinung abgetastet wird (Standard: 120)</translation>
    </message>
    <message>
        <source>Fits the newest model to every frame of every utterance with video (or of the one given by --utterance), frame after frame from the nearest annotated frame, on all cores, and stores shape, c and residual per frame. Frames whose fit looks wrong are flagged.</source>
        <translation>Passt das neueste Modell an jedes Bild jeder Äußerung mit Video (oder der mit --utterance angegebenen) an, Bild für Bild ausgehend vom nächstgelegenen annotierten Bild, auf allen Kernen, und speichert Form, c und Residuum je Bild. Bilder, deren Anpassung falsch aussieht, werden markiert.</translation>
    </message>
    <message>
        <source>Against the sample corpus&apos;s ground truth: %1</source>
        <translation>Verglichen mit den Referenzdaten des Beispielkorpus: %1</translation>
    </message>
    <message>
        <source>note: %1</source>
        <translation>Hinweis: %1</translation>
    </message>
    <message>
        <source>--%1 needs a whole number of at least %2, not &apos;%3&apos;</source>
        <translation>--%1 braucht eine ganze Zahl von mindestens %2, nicht »%3«</translation>
    </message>
    <message>
        <source>--cut-at is &apos;minima&apos; or &apos;extrema&apos;, not &apos;%1&apos;</source>
        <translation>--cut-at ist »minima« oder »extrema«, nicht »%1«</translation>
    </message>
    <message>
        <source>--method is &apos;graph&apos; or &apos;kmeans&apos;, not &apos;%1&apos;</source>
        <translation>--method ist »graph« oder »kmeans«, nicht »%1«</translation>
    </message>
    <message>
        <source>--sweep needs FIRST:LAST:STEP such as 40:600:5, not &apos;%1&apos;</source>
        <translation>--sweep braucht ERSTES:LETZTES:SCHRITT wie 40:600:5, nicht »%1«</translation>
    </message>
    <message>
        <source>interrupted; nothing of this step was stored</source>
        <translation>unterbrochen; von diesem Schritt wurde nichts gespeichert</translation>
    </message>
    <message>
        <source>Segmented: %1</source>
        <translation>Segmentiert: %1</translation>
    </message>
    <message>
        <source>Super-features: %1</source>
        <translation>Super-Merkmale: %1</translation>
    </message>
    <message>
        <source>give either --k K or --sweep FIRST:LAST:STEP</source>
        <translation>entweder --k K oder --sweep ERSTES:LETZTES:SCHRITT angeben</translation>
    </message>
    <message>
        <source>Sweep: %1</source>
        <translation>Durchlauf: %1</translation>
    </message>
    <message>
        <source>Knee: k = %1</source>
        <translation>Knie: k = %1</translation>
    </message>
    <message>
        <source>Clustered: %1</source>
        <translation>Gruppiert: %1</translation>
    </message>
    <message>
        <source>The sweep ends at k = %1, below the %2 gestures</source>
        <translation>Der Durchlauf endet bei k = %1, unter den %2 Gesten</translation>
    </message>
    <message>
        <source>&apos;minima&apos; of speed (default) or every &apos;extrema&apos; (minima and maxima)</source>
        <translation>»minima« der Geschwindigkeit (Vorgabe) oder alle »extrema« (Minima und Maxima)</translation>
    </message>
    <message>
        <source>Gaussian sigma smoothing the speed (default 1/30 s; 0: none)</source>
        <translation>Gauß-Sigma zum Glätten der Geschwindigkeit (Vorgabe 1/30 s; 0: keine)</translation>
    </message>
    <message>
        <source>Shortest gesture in frames (default 3)</source>
        <translation>Kürzeste Geste in Bildern (Vorgabe 3)</translation>
    </message>
    <message>
        <source>MAP weight of the background means (default 10)</source>
        <translation>MAP-Gewicht der Hintergrund-Mittelwerte (Vorgabe 10)</translation>
    </message>
    <message>
        <source>Baum-Welch re-estimations at most (default 20)</source>
        <translation>Höchstens so viele Baum-Welch-Neuschätzungen (Vorgabe 20)</translation>
    </message>
    <message>
        <source>The discovery run (default: the newest)</source>
        <translation>Der Entdeckungslauf (Vorgabe: der neueste)</translation>
    </message>
    <message>
        <source>&apos;graph&apos; (kNN graph + METIS, default) or &apos;kmeans&apos; (k-means++)</source>
        <translation>»graph« (kNN-Graph + METIS, Vorgabe) oder »kmeans« (k-means++)</translation>
    </message>
    <message>
        <source>Cut the tracked utterances into visual gestures</source>
        <translation>Die verfolgten Äußerungen in visuelle Gesten schneiden</translation>
    </message>
    <message>
        <source>Cuts every utterance&apos;s track of the newest appearance model into gestures at the minima of the smoothed speed |dc/dt| (§4.2), with flagged frames interpolated and never cut at, and stores them as a new discovery run. Prints the number of gestures, their mean length in frames and the share spanning two or more phones.</source>
        <translation>Schneidet die Spur jeder Äußerung mit dem neuesten Erscheinungsmodell an den Minima der geglätteten Geschwindigkeit |dc/dt| in Gesten (§4.2), markierte Bilder interpoliert und nie als Schnitt, und speichert sie als neuen Entdeckungslauf. Gibt die Zahl der Gesten, ihre mittlere Länge in Bildern und den Anteil aus, der zwei oder mehr Laute überspannt.</translation>
    </message>
    <message>
        <source>Train the gesture background HMM and compute each gesture&apos;s super-feature</source>
        <translation>Das Hintergrund-HMM der Gesten trainieren und das Super-Merkmal jeder Geste berechnen</translation>
    </message>
    <message>
        <source>Trains the 3-state left-to-right background HMM on [c, dc, ddc] of every gesture of a discovery run by Baum-Welch, MAP-adapts its means to each gesture and stores the adapted means minus the background means (180-D for a 20-D c) with the run, and the HMM as a model (§4.3).</source>
        <translation>Trainiert das Links-rechts-Hintergrund-HMM mit 3 Zuständen auf [c, dc, ddc] jeder Geste eines Entdeckungslaufs mit Baum-Welch, passt seine Mittelwerte per MAP an jede Geste an und speichert die angepassten Mittelwerte minus die Hintergrund-Mittelwerte (180-D bei 20-D c) beim Lauf, und das HMM als Modell (§4.3).</translation>
    </message>
    <message>
        <source>Cluster the super-features into dynamic visemes, or sweep k and find the knee</source>
        <translation>Die Super-Merkmale zu dynamischen Visemen gruppieren, oder k durchlaufen und das Knie finden</translation>
    </message>
    <message>
        <source>Number of visemes</source>
        <translation>Zahl der Viseme</translation>
    </message>
    <message>
        <source>Sweep k over this range</source>
        <translation>k über diesen Bereich durchlaufen</translation>
    </message>
    <message>
        <source>With --sweep: print k, Dm and Dn per k, tab-separated</source>
        <translation>Mit --sweep: k, Dm und Dn je k ausgeben, durch Tabulatoren getrennt</translation>
    </message>
    <message>
        <source>Segment, compute super-features, sweep k and cluster at the knee, in one go</source>
        <translation>Segmentieren, Super-Merkmale berechnen, k durchlaufen und am Knie gruppieren, in einem Zug</translation>
    </message>
    <message>
        <source>Runs segment, superfeatures, cluster --sweep and cluster --k at the knee on a tracked project, with the defaults of each, and prints each step&apos;s report.</source>
        <translation>Führt segment, superfeatures, cluster --sweep und cluster --k am Knie auf einem verfolgten Projekt aus, jeweils mit den Vorgaben, und gibt den Bericht jedes Schritts aus.</translation>
    </message>
    <message>
        <source>Wrote the knee plot to %1</source>
        <translation>Knie-Diagramm nach %1 geschrieben</translation>
    </message>
    <message>
        <source>With a sweep: write the knee plot (Dm, Dn against k) as PNG</source>
        <translation>Mit Durchlauf: das Knie-Diagramm (Dm, Dn über k) als PNG schreiben</translation>
    </message>
    <message>
        <source>With a sweep: write the knee plot as SVG</source>
        <translation>Mit Durchlauf: das Knie-Diagramm als SVG schreiben</translation>
    </message>
    <message>
        <source>Viseme model version %1 is now the current one</source>
        <translation>Visemmodell-Version %1 ist jetzt die aktuelle</translation>
    </message>
    <message>
        <source>The project has no viseme model yet; make one with &apos;dvtool cluster --k K&apos; or &apos;dvtool discover&apos;</source>
        <translation>Das Projekt hat noch kein Visemmodell; eines mit »dvtool cluster --k K« oder »dvtool discover« erstellen</translation>
    </message>
    <message>
        <source>version %1: %2 visemes by %3 from discovery run %4 (%5); %6</source>
        <translation>Version %1: %2 Viseme durch %3 aus Entdeckungslauf %4 (%5); %6</translation>
    </message>
    <message>
        <source>List the viseme model versions, show the current one, or choose another</source>
        <translation>Die Versionen des Visemmodells auflisten, die aktuelle zeigen oder eine andere wählen</translation>
    </message>
    <message>
        <source>Print JSON</source>
        <translation>Als JSON ausgeben</translation>
    </message>
    <message>
        <source>Make version N the current one</source>
        <translation>Version N zur aktuellen machen</translation>
    </message>
    <message>
        <source>sweep %1: k = %2 to %3 in steps of %4 by %5 over discovery run %6; knee k = %7</source>
        <translation>Durchlauf %1: k = %2 bis %3 in Schritten von %4 durch %5 über Entdeckungslauf %6; Knie k = %7</translation>
    </message>
    <message>
        <source>With --k, partitions the kNN similarity graph of the run&apos;s super-features into K visemes with METIS (or k-means++), prints Dm, Dn and phone-context purity, and stores the viseme model as the project&apos;s new current version. With --sweep (the paper: 40:600:5), measures Dm and Dn for every k of the range, prints the knee (Kneedle) (§4.4) and stores the sweep for the studio&apos;s knee plot.</source>
        <translation>Mit --k wird der kNN-Ähnlichkeitsgraph der Super-Merkmale des Laufs mit METIS (oder k-means++) in K Viseme zerlegt, Dm, Dn und die Lautkontext-Reinheit ausgegeben und das Visemmodell als neue aktuelle Version des Projekts gespeichert. Mit --sweep (im Artikel: 40:600:5) werden Dm und Dn für jedes k des Bereichs gemessen, das Knie (Kneedle) ausgegeben (§4.4) und der Durchlauf für das Kniediagramm des Studios gespeichert.</translation>
    </message>
    <message>
        <source>Lists every stored viseme model version (the current one marked with *) and every stored sweep of k. With --json, also the current model: per viseme its name, members, duration, median gesture and phone strings. With --current N, makes version N the current one.</source>
        <translation>Listet jede gespeicherte Version des Visemmodells (die aktuelle mit * markiert) und jeden gespeicherten Durchlauf von k. Mit --json auch das aktuelle Modell: je Visem sein Name, seine Mitglieder, Dauer, Mediangeste und Lautfolgen. Mit --current N wird Version N die aktuelle.</translation>
    </message>
    <message>
        <source>number of visemes k</source>
        <translation>Zahl der Viseme k</translation>
    </message>
    <message>
        <source>Dm (own median)</source>
        <translation>Dm (eigener Median)</translation>
    </message>
    <message>
        <source>Dn (nearest other)</source>
        <translation>Dn (nächstes anderes)</translation>
    </message>
    <message>
        <source>knee k = %1</source>
        <translation>Knie k = %1</translation>
    </message>
    <message>
        <source>Graph method: the largest viseme may hold X times the mean size (default %1)</source>
        <translation>Graphverfahren: das größte Visem darf das X-fache der mittleren Größe fassen (Vorgabe %1)</translation>
    </message>
    <message>
        <source>The sweep&apos;s range (default 40:600:5, ended at a quarter of the gesture count)</source>
        <translation>Der Bereich des Durchlaufs (Vorgabe 40:600:5, endet bei einem Viertel der Zahl der Gesten)</translation>
    </message>
    <message>
        <source>Weight of -log Pr(V|P) in eq 7 (default 0.699)</source>
        <translation>Gewicht von -log Pr(V|P) in Gl. 7 (Standard 0.699)</translation>
    </message>
    <message>
        <source>Weight of the duration mismatch (default 0.3)</source>
        <translation>Gewicht der Dauerabweichung (Standard 0.3)</translation>
    </message>
    <message>
        <source>Weight of the discontinuity (default 0.001)</source>
        <translation>Gewicht der Unstetigkeit (Standard 0.001)</translation>
    </message>
    <message>
        <source>give exactly one of --text, --labels, --utterance and --held-out</source>
        <translation>genau eines von --text, --labels, --utterance und --held-out angeben</translation>
    </message>
    <message>
        <source>give --out FILE (.csv or .json) and/or --video FILE</source>
        <translation>--out DATEI (.csv oder .json) und/oder --video DATEI angeben</translation>
    </message>
    <message>
        <source>--fps must be above 0 and at most 1000</source>
        <translation>--fps muss über 0 und höchstens 1000 sein</translation>
    </message>
    <message>
        <source>--out names a .csv or a .json file</source>
        <translation>--out nennt eine .csv- oder .json-Datei</translation>
    </message>
    <message>
        <source>Utterance &quot;%1&quot;: %2 of discovery</source>
        <translation>Äußerung „%1“: %2 der Entdeckung</translation>
    </message>
    <message>
        <source>held out</source>
        <translation>zurückgehalten</translation>
    </message>
    <message>
        <source>part</source>
        <translation>Teil</translation>
    </message>
    <message>
        <source>%1 phones, %2 visemes: %3</source>
        <translation>%1 Phone, %2 Viseme: %3</translation>
    </message>
    <message>
        <source>Cost %1 (-log Pr %2, duration %3, discontinuity %4); %5 alternatives</source>
        <translation>Kosten %1 (-log Pr %2, Dauer %3, Unstetigkeit %4); %5 Alternativen</translation>
    </message>
    <message>
        <source>%1 frames at %2; bilabials closed: dynamic %3 of %4, static %5 of %4</source>
        <translation>%1 Bilder bei %2; Bilabiale geschlossen: dynamisch %3 von %4, statisch %5 von %4</translation>
    </message>
    <message>
        <source>Wrote c(t) to %1</source>
        <translation>c(t) nach %1 geschrieben</translation>
    </message>
    <message>
        <source>Wrote %1 frames (dynamic visemes left, static baseline right)%2 to %3</source>
        <translation>%1 Bilder (links dynamische Viseme, rechts statischer Vergleich)%2 nach %3 geschrieben</translation>
    </message>
    <message>
        <source> with audio</source>
        <translation> mit Ton</translation>
    </message>
    <message>
        <source>Wrote viseme model %1 (%2 visemes, %3 gestures) with its median gestures to %4</source>
        <translation>Visemmodell %1 (%2 Viseme, %3 Gesten) mit seinen Mediangesten nach %4 geschrieben</translation>
    </message>
    <message>
        <source>Write the current viseme model with its median gestures to a file</source>
        <translation>Das aktuelle Visemmodell mit seinen Mediangesten in eine Datei schreiben</translation>
    </message>
    <message>
        <source>Writes the viseme library synthesis searches (the model, its phone strings and bigrams, and each viseme&apos;s median gesture as c(t)) as one checksummed archive, for exchange and test fixtures.</source>
        <translation>Schreibt die Visembibliothek, in der die Synthese sucht (das Modell, seine Phonfolgen und Bigramme und die Mediangeste jedes Visems als c(t)), als ein Archiv mit Prüfsumme, für Austausch und Testdaten.</translation>
    </message>
    <message>
        <source>Speak this text with Festival and animate it</source>
        <translation>Diesen Text mit Festival sprechen und animieren</translation>
    </message>
    <message>
        <source>Animate the phones tier of a label file</source>
        <translation>Die Phon-Schicht einer Label-Datei animieren</translation>
    </message>
    <message>
        <source>Animate the phones of a corpus utterance</source>
        <translation>Die Phone einer Korpusäußerung animieren</translation>
    </message>
    <message>
        <source>Animate the N-th utterance held out of discovery (1-based)</source>
        <translation>Die N-te von der Entdeckung zurückgehaltene Äußerung animieren (ab 1)</translation>
    </message>
    <message>
        <source>Frame rate of the output (24, 25, 29.97, 30, 60, ...; default: the corpus&apos;s)</source>
        <translation>Bildrate der Ausgabe (24, 25, 29.97, 30, 60, ...; Standard: die des Korpus)</translation>
    </message>
    <message>
        <source>Write c(t) as CSV (frame, time, c1..) or JSON (with phones, visemes, costs, alternatives)</source>
        <translation>c(t) als CSV (Bild, Zeit, c1..) oder JSON (mit Phonen, Visemen, Kosten, Alternativen) schreiben</translation>
    </message>
    <message>
        <source>Write the static baseline&apos;s c(t) as CSV</source>
        <translation>c(t) des statischen Vergleichs als CSV schreiben</translation>
    </message>
    <message>
        <source>Render the AAM faces (dynamic visemes and static baseline) to a video, with the audio</source>
        <translation>Die AAM-Gesichter (dynamische Viseme und statischer Vergleich) als Video mit Ton rendern</translation>
    </message>
    <message>
        <source>Audio for the video (default: Festival&apos;s for --text, the utterance&apos;s own for --utterance)</source>
        <translation>Ton für das Video (Standard: der von Festival bei --text, der eigene der Äußerung bei --utterance)</translation>
    </message>
    <message>
        <source>Runner-up sequences to keep (default 5)</source>
        <translation>Zu behaltende nächstbeste Folgen (Standard 5)</translation>
    </message>
    <message>
        <source>Animate phones with dynamic visemes (and the static baseline)</source>
        <translation>Phone mit dynamischen Visemen animieren (und dem statischen Vergleich)</translation>
    </message>
    <message>
        <source>Finds the lowest-cost sequence of the project&apos;s current dynamic visemes for the phones (eq 7-8), places it (eq 9), concatenates the visemes&apos; median gestures with blended joins, and writes c(t) at the frame rate asked for; optionally a video of the AAM face with the audio. Prints the chosen visemes, their cost and the bilabial closures of both methods.</source>
        <translation>Findet die günstigste Folge der aktuellen dynamischen Viseme des Projekts für die Phone (Gl. 7-8), platziert sie (Gl. 9), verkettet die Mediangesten der Viseme mit überblendeten Übergängen und schreibt c(t) in der gewünschten Bildrate; auf Wunsch ein Video des AAM-Gesichts mit Ton. Gibt die gewählten Viseme, ihre Kosten und die bilabialen Verschlüsse beider Methoden aus.</translation>
    </message>
    <message>
        <source>Training sentences re-synthesised from their known visemes (default 50)</source>
        <translation>Trainingssätze, aus ihren bekannten Visemen neu synthetisiert (Standard 50)</translation>
    </message>
    <message>
        <source>Held-out sentences to animate (default: all)</source>
        <translation>Zurückgehaltene Sätze zum Animieren (Standard: alle)</translation>
    </message>
    <message>
        <source>Print JSON, with every sentence&apos;s scores</source>
        <translation>JSON ausgeben, mit den Werten jedes Satzes</translation>
    </message>
    <message>
        <source>The paper&apos;s objective evaluation (Table 2) for dynamic visemes and the static baseline</source>
        <translation>Die objektive Auswertung des Artikels (Tabelle 2) für dynamische Viseme und den statischen Vergleich</translation>
    </message>
    <message>
        <source>Compares generated c(t) with the tracked c(t): training sentences re-synthesised from their own viseme sequence, held-out sentences (see &apos;dvtool discover --hold-out&apos;) through the search. Prints the RMS error&apos;s mean and standard deviation over sentences for both methods, bilabial-closure recall, and the largest jumps at viseme joins against the tracked data&apos;s speed.</source>
        <translation>Vergleicht erzeugtes c(t) mit dem verfolgten c(t): Trainingssätze aus ihrer eigenen Visemfolge neu synthetisiert, zurückgehaltene Sätze (siehe &apos;dvtool discover --hold-out&apos;) über die Suche. Gibt Mittelwert und Standardabweichung des RMS-Fehlers über die Sätze für beide Methoden aus, die Trefferquote bilabialer Verschlüsse und die größten Sprünge an Visemübergängen gegenüber der Geschwindigkeit der verfolgten Daten.</translation>
    </message>
    <message>
        <source>--hold-out takes a number of utterances, not &quot;%1&quot;</source>
        <translation>--hold-out erwartet eine Anzahl von Äußerungen, nicht „%1“</translation>
    </message>
    <message>
        <source>Leave N tracked utterances, spread evenly, out of discovery, for &apos;dvtool evaluate&apos; (the paper held out 50)</source>
        <translation>N verfolgte Äußerungen, gleichmäßig verteilt, von der Entdeckung zurückhalten, für &apos;dvtool evaluate&apos; (der Artikel hielt 50 zurück)</translation>
    </message>
    <message>
        <source>Typed text, spoken by Festival for its phones</source>
        <translation>Eingegebener Text, den Festival spricht, um seine Laute zu erhalten</translation>
    </message>
    <message>
        <source>A label file with a phones tier</source>
        <translation>Eine Etikettendatei mit einer Lautebene</translation>
    </message>
    <message>
        <source>An utterance of the project</source>
        <translation>Eine Äußerung des Projekts</translation>
    </message>
    <message>
        <source>The N-th utterance held out of discovery (from 1)</source>
        <translation>Die N-te von der Entdeckung zurückgehaltene Äußerung (ab 1)</translation>
    </message>
    <message>
        <source>Formats and their options (--option KEY=VALUE):</source>
        <translation>Formate und ihre Optionen (--option KEY=VALUE):</translation>
    </message>
    <message>
        <source>
  (no curve-exporter plugins were found; see &apos;dvtool plugins&apos;)</source>
        <translation>
  (keine Kurvenexporter-Plugins gefunden; siehe »dvtool plugins«)</translation>
    </message>
    <message>
        <source>give --out FILE</source>
        <translation>--out FILE angeben</translation>
    </message>
    <message>
        <source>--option takes KEY=VALUE, not &apos;%1&apos;</source>
        <translation>--option erwartet KEY=VALUE, nicht »%1«</translation>
    </message>
    <message>
        <source>no curve format writes &apos;%1&apos;; give --format (see &apos;dvtool export --help&apos;)</source>
        <translation>kein Kurvenformat schreibt »%1«; --format angeben (siehe »dvtool export --help«)</translation>
    </message>
    <message>
        <source>this format does not sample frames; --fps applies to glTF (linear) and the tables</source>
        <translation>dieses Format tastet keine Bilder ab; --fps gilt für glTF (linear) und die Tabellen</translation>
    </message>
    <message>
        <source>%1 phones, %2 visemes: %3 curves of rig &apos;%4&apos; with %5 keys over %6 s, written to %7</source>
        <translation>%1 Laute, %2 Viseme: %3 Kurven des Rigs »%4« mit %5 Keys über %6 s, nach %7 geschrieben</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>Hinweis: %1</translation>
    </message>
    <message>
        <source>The rig (needed when the project has several)</source>
        <translation>Das Rig (nötig, wenn das Projekt mehrere hat)</translation>
    </message>
    <message>
        <source>anim (Maya), gltf or glb (glTF 2.0), json or csv (tables); default: by --out&apos;s extension</source>
        <translation>anim (Maya), gltf oder glb (glTF 2.0), json oder csv (Tabellen); Standard: nach der Endung von --out</translation>
    </message>
    <message>
        <source>The file to write</source>
        <translation>Die zu schreibende Datei</translation>
    </message>
    <message>
        <source>Frame rate of sampled output (tables, LINEAR glTF; default: the rig&apos;s)</source>
        <translation>Bildrate der abgetasteten Ausgabe (Tabellen, glTF mit LINEAR; Standard: die des Rigs)</translation>
    </message>
    <message>
        <source>An exporter&apos;s own option, such as interpolation=linear for glTF (repeatable; listed below)</source>
        <translation>Eine eigene Option eines Exporters, etwa interpolation=linear für glTF (wiederholbar; unten aufgelistet)</translation>
    </message>
    <message>
        <source>Export a sentence as curves for a rig (Maya .anim, glTF, JSON, CSV)</source>
        <translation>Einen Satz als Kurven für ein Rig exportieren (Maya .anim, glTF, JSON, CSV)</translation>
    </message>
    <message>
        <source>Animates the phones with the project&apos;s current dynamic visemes (eq 7-9), concatenates the rig&apos;s curves of each chosen viseme exactly as the visemes&apos; gestures are concatenated, and writes one curve per control with its keys; no frames are baked unless the format samples them. The rig&apos;s per-viseme curves come from &apos;dvtool rig map&apos; or from the Rig editor. The formats come from plugins: see &apos;dvtool plugins&apos;.

</source>
        <translation>Animiert die Laute mit den aktuellen dynamischen Visemen des Projekts (Gl. 7-9), verkettet die Kurven des Rigs für jedes gewählte Visem genau so, wie die Gesten der Viseme verkettet werden, und schreibt je Regler eine Kurve mit ihren Keys; Bilder werden nur gebacken, wenn das Format sie abtastet. Die Kurven des Rigs je Visem stammen aus »dvtool rig map« oder aus dem Rig-Editor. Die Formate stammen aus Plugins: siehe »dvtool plugins«.

</translation>
    </message>
    <message>
        <source>--fps needs a frame rate above 0, not &apos;%1&apos;</source>
        <translation>--fps erwartet eine Bildrate über 0, nicht »%1«</translation>
    </message>
    <message>
        <source>give either a rig FILE or --sample-rig</source>
        <translation>entweder eine Rig-Datei FILE oder --sample-rig angeben</translation>
    </message>
    <message>
        <source>Imported the sample rig as &apos;%1&apos;: %2 controls (ARKit names), %3 vertices, the 34 landmark vertices marked; it reproduces the synthetic sample mouth to %4% of the mouth width (RMS)</source>
        <translation>Beispiel-Rig als »%1« importiert: %2 Regler (ARKit-Namen), %3 Vertices, die 34 Landmarken-Vertices markiert; es gibt den synthetischen Beispielmund bis auf %4 % der Mundbreite genau wieder (RMS)</translation>
    </message>
    <message numerus="yes">
        <source>Imported rig &apos;%1&apos; (%2): %n control(s), %3 part(s), %4 vertices, %5 triangles, read in %6 ms</source>
        <translation>
            <numerusform>Rig »%1« (%2) importiert: %n Regler, %3 Teilnetz(e), %4 Vertices, %5 Dreiecke, gelesen in %6 ms</numerusform>
            <numerusform>Rig »%1« (%2) importiert: %n Regler, %3 Teilnetz(e), %4 Vertices, %5 Dreiecke, gelesen in %6 ms</numerusform>
        </translation>
    </message>
    <message>
        <source>The project has no rigs; add one with &apos;dvtool rig import&apos;</source>
        <translation>Das Projekt hat keine Rigs; eines mit »dvtool rig import« hinzufügen</translation>
    </message>
    <message>
        <source>name	format	controls	parts	vertices	fps	source</source>
        <translation>Name	Format	Regler	Teilnetze	Vertices	fps	Quelle</translation>
    </message>
    <message>
        <source>Rig &apos;%1&apos;: %2 landmark vertices marked, %3 of 34 now set</source>
        <translation>Rig »%1«: %2 Landmarken-Vertices markiert, jetzt %3 von 34 gesetzt</translation>
    </message>
    <message>
        <source>--smoothness, --prior and --frames must not be negative</source>
        <translation>--smoothness, --prior und --frames dürfen nicht negativ sein</translation>
    </message>
    <message>
        <source>Import a character rig (glTF, GLB, VRM, or an OBJ set)</source>
        <translation>Ein Figuren-Rig importieren (glTF, GLB, VRM oder ein Satz OBJ-Dateien)</translation>
    </message>
    <message>
        <source>Reads a rig, a neutral mesh with named blendshape controls, and stores it in the project. glTF 2.0 (.gltf, .glb) and VRM (.vrm) files give their morph targets, named by the mesh&apos;s or the primitive&apos;s extras.targetNames; targets of the same name share one control. For an .obj, the file is the neutral mesh and every other .obj in its folder is a target with the same vertices, named by its file name. Files that require an extension DV Studio does not decode (such as EXT_meshopt_compression or KHR_draco_mesh_compression) are refused.</source>
        <translation>Liest ein Rig – ein neutrales Netz mit benannten Blendshape-Reglern – und speichert es im Projekt. Dateien in glTF 2.0 (.gltf, .glb) und VRM (.vrm) liefern ihre Morph-Targets, benannt nach extras.targetNames des Netzes oder des Primitivs; Targets gleichen Namens teilen sich einen Regler. Bei einer .obj-Datei ist die Datei das neutrale Netz, und jede andere .obj-Datei in ihrem Ordner ist ein Target mit denselben Vertices, benannt nach ihrem Dateinamen. Dateien, die eine Erweiterung voraussetzen, die DV Studio nicht dekodiert (etwa EXT_meshopt_compression oder KHR_draco_mesh_compression), werden abgelehnt.</translation>
    </message>
    <message>
        <source>The rig&apos;s name in the project (default: the file&apos;s name)</source>
        <translation>Der Name des Rigs im Projekt (Standard: der Name der Datei)</translation>
    </message>
    <message>
        <source>Import DV Studio&apos;s sample rig instead of a file: a lower face with ARKit-named controls, made for the synthetic sample corpus, its landmark vertices already marked</source>
        <translation>Statt einer Datei das Beispiel-Rig von DV Studio importieren: eine untere Gesichtshälfte mit nach ARKit benannten Reglern, passend zum synthetischen Beispielkorpus, mit bereits markierten Landmarken-Vertices</translation>
    </message>
    <message>
        <source>The rig&apos;s frame rate, for exports counted in frames (default 25)</source>
        <translation>Die Bildrate des Rigs für Exporte, die in Bildern zählen (Standard: 25)</translation>
    </message>
    <message>
        <source>List the project&apos;s rigs</source>
        <translation>Die Rigs des Projekts auflisten</translation>
    </message>
    <message>
        <source>Prints one line per rig: its name, format, controls, mesh parts, vertices, frame rate and the file it came from, separated by tabs.</source>
        <translation>Gibt je Rig eine Zeile aus: Name, Format, Regler, Teilnetze, Vertices, Bildrate und die Datei, aus der es stammt, durch Tabulatoren getrennt.</translation>
    </message>
    <message>
        <source>Mark which rig vertices stand for the 34 landmarks</source>
        <translation>Markieren, welche Vertices des Rigs für die 34 Landmarken stehen</translation>
    </message>
    <message>
        <source>Reads FILE, one &quot;point,part,vertex&quot; line per landmark (point 0-33 in the lips-and-jaw scheme&apos;s order; part and vertex index the rig&apos;s mesh parts and their vertices, as the Rig editor shows them), and marks those vertices on the rig. A header line starting with &quot;point&quot; and lines starting with # are skipped.</source>
        <translation>Liest FILE, je Landmarke eine Zeile »point,part,vertex« (point 0-33 in der Reihenfolge des Schemas für Lippen und Kiefer; part und vertex indizieren die Teilnetze des Rigs und deren Vertices, wie der Rig-Editor sie zeigt), und markiert diese Vertices am Rig. Eine Kopfzeile, die mit »point« beginnt, und Zeilen, die mit # beginnen, werden übersprungen.</translation>
    </message>
    <message>
        <source>Fit the rig&apos;s geometric mapping and fill its per-viseme curves</source>
        <translation>Die geometrische Zuordnung des Rigs anpassen und seine Kurven je Visem füllen</translation>
    </message>
    <message>
        <source>Fits the mapping from the AAM&apos;s shape to the rig&apos;s controls (Ceres, bounded least squares with a smoothness term and a small prior toward rest) on the current viseme model&apos;s training sentences, stores it, and fills the rig&apos;s curves of every viseme from its median gesture. Curves edited by hand are kept unless --replace-edited. Prints the residuals: per frame and per landmark, in mouth widths, and the time per frame.</source>
        <translation>Passt die Zuordnung von der Form des AAM zu den Reglern des Rigs auf den Trainingssätzen des aktuellen Visemmodells an (Ceres, beschränkte kleinste Quadrate mit einem Glättungsterm und einem kleinen A-priori-Term zur Ruhelage hin), speichert sie und füllt die Kurven des Rigs für jedes Visem aus dessen Mediangeste. Von Hand bearbeitete Kurven bleiben erhalten, außer mit --replace-edited. Gibt die Residuen aus: je Bild und je Landmarke, in Mundbreiten, sowie die Zeit je Bild.</translation>
    </message>
    <message>
        <source>Weight of the change from the frame before (default 1e-4)</source>
        <translation>Gewicht der Änderung gegenüber dem vorigen Bild (Standard: 1e-4)</translation>
    </message>
    <message>
        <source>Weight of the pull toward rest (default 1e-6)</source>
        <translation>Gewicht des Zugs zur Ruhelage (Standard: 1e-6)</translation>
    </message>
    <message>
        <source>Training frames to fit on, spread over the sentences (default 2000; 0: all)</source>
        <translation>Trainingsbilder für die Anpassung, über die Sätze verteilt (Standard: 2000; 0: alle)</translation>
    </message>
    <message>
        <source>Also refill curves edited by hand</source>
        <translation>Auch von Hand bearbeitete Kurven neu füllen</translation>
    </message>
    <message>
        <source>Fit the example-based mapping instead, from posed frames: a CSV file with the header utterance,frame,&lt;control&gt;,... (controls not named rest at neutral)</source>
        <translation>Stattdessen die beispielbasierte Zuordnung aus posierten Bildern anpassen: eine CSV-Datei mit der Kopfzeile utterance,frame,&lt;control&gt;,... (nicht aufgeführte Regler bleiben auf ihrem Neutralwert)</translation>
    </message>
    <message>
        <source>The example-based mapping&apos;s ridge weight (default 0.1)</source>
        <translation>Das Gewicht der Ridge-Regularisierung der beispielbasierten Zuordnung (Standard: 0.1)</translation>
    </message>
    <message>
        <source>--from is frames, images or all, not &apos;%1&apos;</source>
        <translation>--from ist frames, images oder all, nicht »%1«</translation>
    </message>
    <message>
        <source>Build the active appearance model from the annotated frames and images</source>
        <translation>Das AAM aus den annotierten Videobildern und Bildern erstellen</translation>
    </message>
    <message>
        <source>Builds the AAM of §4.1 from every annotated frame and image (or those --from says): shape model, two-segment appearance model (inner mouth and the rest) and the combined model whose parameters c describe each frame, and stores it in the project as its newest model.</source>
        <translation>Erstellt das AAM aus §4.1 aus jedem annotierten Videobild und Bild (oder aus denen, die --from angibt): Formmodell, zweiteiliges Erscheinungsmodell (Mundinneres und der Rest) und das kombinierte Modell, dessen Parameter c jedes Bild beschreiben, und speichert es im Projekt als dessen neuestes Modell.</translation>
    </message>
    <message>
        <source>Build from annotated video frames, annotated images of the image sets, or both (default all)</source>
        <translation>Aus annotierten Videobildern, annotierten Bildern der Bildsätze oder beidem erstellen (Standard: all)</translation>
    </message>
    <message>
        <source>the project has no image set; import one with &apos;dvtool images import&apos;</source>
        <translation>das Projekt hat keinen Bildsatz; importieren Sie einen mit »dvtool images import«</translation>
    </message>
    <message numerus="yes">
        <source>the project has %n image set(s); say which with --set NAME</source>
        <translation>
            <numerusform>das Projekt hat %n Bildsatz; geben Sie ihn mit --set NAME an</numerusform>
            <numerusform>das Projekt hat %n Bildsätze; geben Sie mit --set NAME an, welchen</numerusform>
        </translation>
    </message>
    <message>
        <source>the project has no image set &apos;%1&apos;</source>
        <translation>das Projekt hat keinen Bildsatz »%1«</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n image(s) into the image set &apos;%1&apos;: %2 with landmarks, %3 with a face box</source>
        <translation>
            <numerusform>%n Bild in den Bildsatz »%1« importiert: %2 mit Landmarken, %3 mit Gesichtsrahmen</numerusform>
            <numerusform>%n Bilder in den Bildsatz »%1« importiert: %2 mit Landmarken, %3 mit Gesichtsrahmen</numerusform>
        </translation>
    </message>
    <message>
        <source>No image sets.</source>
        <translation>Keine Bildsätze.</translation>
    </message>
    <message numerus="yes">
        <source>%1	%n image(s), %2 annotated	%3</source>
        <translation>
            <numerusform>%1	%n Bild, %2 annotiert	%3</numerusform>
            <numerusform>%1	%n Bilder, %2 annotiert	%3</numerusform>
        </translation>
    </message>
    <message>
        <source>--format is pts or dlib, not &apos;%1&apos;</source>
        <translation>--format ist pts oder dlib, nicht »%1«</translation>
    </message>
    <message>
        <source>--out FILE.xml is required</source>
        <translation>--out FILE.xml ist erforderlich</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n .pts file(s) of &apos;%1&apos; to %2 (the 34-point lips-and-jaw scheme, not iBUG-68)</source>
        <translation>
            <numerusform>%n .pts-Datei von »%1« nach %2 geschrieben (das 34-Punkte-Schema für Lippen und Kiefer, nicht iBUG-68)</numerusform>
            <numerusform>%n .pts-Dateien von »%1« nach %2 geschrieben (das 34-Punkte-Schema für Lippen und Kiefer, nicht iBUG-68)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n image(s) of &apos;%1&apos; to %2 (parts 00-33 of the 34-point scheme, not iBUG-68)</source>
        <translation>
            <numerusform>%n Bild von »%1« nach %2 geschrieben (Teile 00-33 des 34-Punkte-Schemas, nicht iBUG-68)</numerusform>
            <numerusform>%n Bilder von »%1« nach %2 geschrieben (Teile 00-33 des 34-Punkte-Schemas, nicht iBUG-68)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Found a face in %1 of %n image(s) of &apos;%2&apos;</source>
        <translation>
            <numerusform>In %1 von %n Bild von »%2« ein Gesicht gefunden</numerusform>
            <numerusform>In %1 von %n Bildern von »%2« ein Gesicht gefunden</numerusform>
        </translation>
    </message>
    <message>
        <source>no face found: %1</source>
        <translation>kein Gesicht gefunden: %1</translation>
    </message>
    <message>
        <source>--set NAME is required</source>
        <translation>--set NAME ist erforderlich</translation>
    </message>
    <message numerus="yes">
        <source>Removed the image set &apos;%1&apos; and its %n annotation(s)</source>
        <translation>
            <numerusform>Bildsatz »%1« und seine %n Annotation entfernt</numerusform>
            <numerusform>Bildsatz »%1« und seine %n Annotationen entfernt</numerusform>
        </translation>
    </message>
    <message>
        <source>The image set (not needed when there is one)</source>
        <translation>Der Bildsatz (nicht nötig, wenn es nur einen gibt)</translation>
    </message>
    <message>
        <source>Import a folder of face photos, or a dlib/imglab XML file, as an image set</source>
        <translation>Einen Ordner mit Gesichtsfotos oder eine dlib/imglab-XML-Datei als Bildsatz importieren</translation>
    </message>
    <message>
        <source>Adds an image set to the project. A folder: every image in it (.jpg, .png, .ppm, .bmp, .tif, .webp), with the landmarks of the .pts file of the same name when there is one (iBUG-68 files are converted to the 34-point lips-and-jaw scheme; 34-point files are taken as they are). A dlib/imglab XML file: its images with their face boxes and parts (68 parts 00-67 are iBUG-68; 34 parts are the scheme&apos;s own). The images stay where they are; the project refers to them.</source>
        <translation>Fügt dem Projekt einen Bildsatz hinzu. Ein Ordner: jedes Bild darin (.jpg, .png, .ppm, .bmp, .tif, .webp), mit den Landmarken der gleichnamigen .pts-Datei, sofern vorhanden (iBUG-68-Dateien werden in das 34-Punkte-Schema für Lippen und Kiefer umgewandelt; 34-Punkte-Dateien werden unverändert übernommen). Eine dlib/imglab-XML-Datei: ihre Bilder mit ihren Gesichtsrahmen und Teilen (68 Teile 00-67 sind iBUG-68; 34 Teile gehören zum Schema selbst). Die Bilder bleiben, wo sie sind; das Projekt verweist auf sie.</translation>
    </message>
    <message>
        <source>The set&apos;s name (default: the folder&apos;s or file&apos;s name)</source>
        <translation>Der Name des Satzes (Standard: der Name des Ordners oder der Datei)</translation>
    </message>
    <message>
        <source>List the image sets, or the images of one</source>
        <translation>Die Bildsätze auflisten oder die Bilder eines Bildsatzes</translation>
    </message>
    <message>
        <source>Without --set: one line per image set (name, images, annotated, folder). With --set: one line per image (file, size, where its landmarks came from or &apos;-&apos;, its face box).</source>
        <translation>Ohne --set: eine Zeile pro Bildsatz (Name, Bilder, annotiert, Ordner). Mit --set: eine Zeile pro Bild (Datei, Größe, Herkunft der Landmarken oder »-«, Gesichtsrahmen).</translation>
    </message>
    <message>
        <source>List this set&apos;s images</source>
        <translation>Die Bilder dieses Satzes auflisten</translation>
    </message>
    <message>
        <source>Export an image set&apos;s landmarks as .pts files or dlib XML</source>
        <translation>Die Landmarken eines Bildsatzes als .pts-Dateien oder dlib-XML exportieren</translation>
    </message>
    <message>
        <source>--format pts writes DIR/&lt;image&gt;.pts for every annotated image and copies the images beside them, so DIR is an image set of its own. The points are the 34-point lips-and-jaw scheme: such a file has the layout of an iBUG .pts file but is not iBUG-68. --format dlib writes one dlib/imglab XML file (parts 00-33 of the scheme) whose image paths are relative to it; coordinates are whole numbers, as dlib&apos;s tools require, unless --exact.</source>
        <translation>--format pts schreibt DIR/&lt;image&gt;.pts für jedes annotierte Bild und kopiert die Bilder daneben, sodass DIR selbst ein Bildsatz ist. Die Punkte folgen dem 34-Punkte-Schema für Lippen und Kiefer: Eine solche Datei hat den Aufbau einer iBUG-.pts-Datei, ist aber nicht iBUG-68. --format dlib schreibt eine dlib/imglab-XML-Datei (Teile 00-33 des Schemas), deren Bildpfade relativ zu ihr sind; die Koordinaten sind ganze Zahlen, wie es die Werkzeuge von dlib verlangen, außer mit --exact.</translation>
    </message>
    <message>
        <source>The format (default pts)</source>
        <translation>Das Format (Standard: pts)</translation>
    </message>
    <message>
        <source>The folder (pts) or file (dlib) to write (required)</source>
        <translation>Der zu schreibende Ordner (pts) bzw. die Datei (dlib) (erforderlich)</translation>
    </message>
    <message>
        <source>pts: do not copy the images</source>
        <translation>pts: die Bilder nicht kopieren</translation>
    </message>
    <message>
        <source>dlib: write coordinates with 6 decimals</source>
        <translation>dlib: Koordinaten mit 6 Nachkommastellen schreiben</translation>
    </message>
    <message>
        <source>Find the face box of each image with OpenCV&apos;s face detector</source>
        <translation>Den Gesichtsrahmen jedes Bildes mit dem Gesichtsdetektor von OpenCV finden</translation>
    </message>
    <message>
        <source>Runs OpenCV&apos;s Haar frontal-face cascade (Debian&apos;s package opencv-data) on every image of the set that has no face box yet, and stores the largest face found. The landmarks editor places the mean shape in the lower part of the box. Turned or tilted faces are often missed: draw those boxes by hand.</source>
        <translation>Wendet die Haar-Kaskade für frontale Gesichter von OpenCV (Debian-Paket opencv-data) auf jedes Bild des Satzes an, das noch keinen Gesichtsrahmen hat, und speichert das größte gefundene Gesicht. Der Landmarken-Editor setzt die mittlere Form in den unteren Teil des Rahmens. Gedrehte oder geneigte Gesichter werden oft übersehen: Zeichnen Sie diese Rahmen von Hand.</translation>
    </message>
    <message>
        <source>Also images that have a box</source>
        <translation>Auch Bilder, die bereits einen Rahmen haben</translation>
    </message>
    <message>
        <source>Remove an image set and its landmarks from the project</source>
        <translation>Einen Bildsatz und seine Landmarken aus dem Projekt entfernen</translation>
    </message>
    <message>
        <source>Removes the set, its images and their annotations from the project (the image files stay).</source>
        <translation>Entfernt den Satz, seine Bilder und deren Annotationen aus dem Projekt (die Bilddateien bleiben erhalten).</translation>
    </message>
    <message>
        <source>The set to remove (required)</source>
        <translation>Der zu entfernende Satz (erforderlich)</translation>
    </message>
    <message>
        <source>textgrid, phn, wrd, lab, mlf, segs, align, or a plugin&apos;s such as eaf (default: by FILE&apos;s extension); Buckeye .phones/.words are read only</source>
        <translation>textgrid, phn, wrd, lab, mlf, segs, align oder das eines Plugins wie eaf (Standard: nach der Endung von FILE); Buckeye-.phones/.words werden nur gelesen</translation>
    </message>
    <message>
        <source>Imports one utterance from its files (a video, an optional WAV or FLAC, and label files), or every utterance of FOLDER, matching files by base name: clip.mp4, clip.wav and clip.TextGrid make the utterance &apos;clip&apos;. Label formats: Praat TextGrid, TIMIT .phn/.wrd, HTK .lab/.mlf, Festival .segs, GRID .align, Buckeye .phones/.words, and ELAN .eaf (plugin). A .lab holding only words is taken as the transcript. Problems a reader worked around (an ELAN annotation of no length, left out) are printed as warnings with their file and line. Each utterance is committed on its own: an interrupted import keeps what it finished, and running it again imports the rest.</source>
        <translation>Importiert eine Äußerung aus ihren Dateien (ein Video, optional eine WAV- oder FLAC-Datei und Etikettendateien) oder jede Äußerung von FOLDER, wobei Dateien über den Basisnamen zugeordnet werden: clip.mp4, clip.wav und clip.TextGrid ergeben die Äußerung »clip«. Etikettenformate: Praat TextGrid, TIMIT .phn/.wrd, HTK .lab/.mlf, Festival .segs, GRID .align, Buckeye .phones/.words und ELAN .eaf (Plugin). Eine .lab-Datei, die nur Wörter enthält, wird als Transkript übernommen. Probleme, die ein Leser umgangen hat (eine ELAN-Annotation ohne Länge, ausgelassen), werden als Warnungen mit Datei und Zeile ausgegeben. Jede Äußerung wird einzeln festgeschrieben: Ein unterbrochener Import behält, was er abgeschlossen hat, und ein erneuter Aufruf importiert den Rest.</translation>
    </message>
    <message>
        <source>--head-motion is slight, still, realistic, large or a factor of realistic from 0 to 8, not &apos;%1&apos;</source>
        <translation>--head-motion ist slight, still, realistic, large oder ein Faktor von realistic zwischen 0 und 8, nicht »%1«</translation>
    </message>
    <message>
        <source>How the head moves: slightly, a few pixels (default); not at all; as in conversation (sway, roll, leaning in, nods); twice that; or FACTOR times realistic</source>
        <translation>Wie sich der Kopf bewegt: leicht, um wenige Pixel (Standard); gar nicht; wie im Gespräch (Schwanken, Neigen, Vorbeugen, Nicken); doppelt so stark; oder FACTOR-mal realistic</translation>
    </message>
    <message>
        <source>--format must be csv or pts, not &apos;%1&apos;</source>
        <translation>--format muss csv oder pts sein, nicht »%1«</translation>
    </message>
    <message>
        <source>--out FILE.csv is required</source>
        <translation>--out FILE.csv ist erforderlich</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n frame(s) of %1 utterance(s), tracked with model %2, to %3</source>
        <translation>
            <numerusform>%n Bild von %1 Äußerung(en), verfolgt mit Modell %2, nach %3 geschrieben</numerusform>
            <numerusform>%n Bilder von %1 Äußerung(en), verfolgt mit Modell %2, nach %3 geschrieben</numerusform>
        </translation>
    </message>
    <message>
        <source>Export tracked landmarks, flags, residuals and c</source>
        <translation>Verfolgte Landmarken, Markierungen, Residuen und c exportieren</translation>
    </message>
    <message>
        <source>Writes the tracks of the newest appearance model, of every tracked utterance or of those given by --utterance. CSV: one row per frame with utterance, frame, time (s), flagged, reinitialised, annotated, residual, the 34 points x0,y0..x33,y33 (image pixels, in the lips-and-jaw scheme&apos;s order: jaw 0-13, outer lip 14-25, inner lip 26-33) and c1..cN; numbers read back exactly. pts: one iBUG-style file per frame, UTTERANCE_FRAME.pts, which &apos;landmarks import&apos; reads back.</source>
        <translation>Schreibt die Spuren des neuesten AAM, für jede verfolgte Äußerung oder für die mit --utterance angegebenen. CSV: eine Zeile pro Bild mit Äußerung, Bild, Zeit (s), markiert, neu initialisiert, annotiert, Residuum, den 34 Punkten x0,y0..x33,y33 (Bildpixel, in der Reihenfolge des Schemas für Lippen und Kiefer: Kiefer 0-13, äußere Lippe 14-25, innere Lippe 26-33) und c1..cN; Zahlen werden exakt zurückgelesen. pts: eine Datei im iBUG-Stil pro Bild, UTTERANCE_FRAME.pts, die »landmarks import« zurückliest.</translation>
    </message>
    <message>
        <source>The file format (default csv)</source>
        <translation>Das Dateiformat (Standard: csv)</translation>
    </message>
    <message>
        <source>The CSV file, or the folder for .pts files (required)</source>
        <translation>Die CSV-Datei oder der Ordner für .pts-Dateien (erforderlich)</translation>
    </message>
    <message>
        <source>Only this utterance (may be repeated)</source>
        <translation>Nur diese Äußerung (mehrfach möglich)</translation>
    </message>
    <message>
        <source>--jaw-rim needs a number such as 0.35, not &apos;%1&apos;</source>
        <translation>--jaw-rim braucht eine Zahl wie 0.35, nicht &apos;%1&apos;</translation>
    </message>
    <message>
        <source>Band outside the jaw line the appearance covers, as a fraction of each jaw point&apos;s distance from the mouth (0 to 0.5; 0 none; default 0.35 from video frames only, none when images are among the training frames)</source>
        <translation>Band außerhalb der Kieferlinie, das die Erscheinung mit abdeckt, als Anteil des Abstands jedes Kieferpunkts vom Mund (0 bis 0,5; 0 keins; Vorgabe 0,35 nur aus Videobildern, keins, wenn Bilder unter den Trainingsbildern sind)</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>DV Studio: dynamic visemes from speech video, speech animation for any character.</source>
        <translation>DV Studio: dynamische Viseme aus Sprachvideos, Sprachanimation für jede Figur.</translation>
    </message>
    <message>
        <source>The project (.dvproj) to open.</source>
        <translation>Das zu öffnende Projekt (.dvproj).</translation>
    </message>
    <message>
        <source>Open the labelling editor and play the first utterance.</source>
        <translation>Den Etikettier-Editor öffnen und die erste Äußerung abspielen.</translation>
    </message>
    <message>
        <source>Open the Animate editor on the first sentence held out of discovery.</source>
        <translation>Den Animations-Editor mit dem ersten von der Entdeckung zurückgehaltenen Satz öffnen.</translation>
    </message>
    <message>
        <source>Open the Rig editor on the project&apos;s first rig.</source>
        <translation>Den Rig-Editor mit dem ersten Rig des Projekts öffnen.</translation>
    </message>
</context>
</TS>
