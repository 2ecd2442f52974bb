<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>QProgressDialog</name>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::AddBoundary</name>
    <message>
        <source>Add Boundary</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::AnimateCommands</name>
    <message>
        <source>Animate &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Force %1 on %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Release the Viseme on %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set the Weight %1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset the Weights to the Paper&apos;s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::AnimateEditor</name>
    <message>
        <source>Animate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Speak</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Label File...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dynamic visemes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Static visemes (baseline)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracked (ground truth)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Previous Frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play / Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next Frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom In</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom Out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type a sentence to animate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speak the sentence with Festival and animate its phones</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open Label File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label files (*.TextGrid *.textgrid *.lab *.phn *.align *.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A corpus sentence: animated from its phones and shown against its tracked face</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corpus sentence:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure 14: component of c</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The appearance-model parameter plotted against time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No project is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the viseme model...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the viseme model was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This project cannot be animated yet: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Viseme model version %1: %n viseme(s). Type a sentence, open a label file or choose a corpus sentence.</source>
        <translation>
            <numerusform>Viseme model version %1: %n viseme. Type a sentence, open a label file or choose a corpus sentence.</numerusform>
            <numerusform>Viseme model version %1: %n visemes. Type a sentence, open a label file or choose a corpus sentence.</numerusform>
        </translation>
    </message>
    <message>
        <source>(choose one)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (held out)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type a sentence first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No folder for the spoken audio: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speaking with Festival...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speaking was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sentence cannot be spoken: %1 (a label file or a corpus sentence can still be animated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Force a viseme on %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — sequence cost %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The best sequence with %1 on %2 costs %3 (eq 7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No viseme covers these phones</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Release the Forced Viseme</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; on %2, %3–%4 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (forced)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (phones only contained in a member&apos;s string)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>log Pr(phones | v), eq 8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>log Pr(v | previous)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>duration |ln(span / mean)|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>discontinuity d</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this unit&apos;s weighted cost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sequence total %1 (−log Pr %2, t&lt;sub&gt;s&lt;/sub&gt; %3, d %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;Runners-up&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;%1. total %2 (+%3): %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No animation: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type a sentence, open a label file or choose a corpus sentence</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to animate yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1: %n viseme(s), cost %2; bilabial closure %3 of %4 (dynamic), %5 of %6 (static)</source>
        <translation>
            <numerusform>%1: %n viseme, cost %2; bilabial closure %3 of %4 (dynamic), %5 of %6 (static)</numerusform>
            <numerusform>%1: %n visemes, cost %2; bilabial closure %3 of %4 (dynamic), %5 of %6 (static)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>; %n forced</source>
        <translation>
            <numerusform>; %n forced</numerusform>
            <numerusform>; %n forced</numerusform>
        </translation>
    </message>
    <message>
        <source>Hover a viseme for its costs; right-click a viseme or a span of phones to force another.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1, %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (flagged)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The track ends at frame %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tracked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dynamic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>static</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; RMS error against tracked: %1 (dynamic), %2 (static)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paper&apos;s Defaults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weights of eq 7:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α (alpha): the weight of −log Pr(V|P), eq 8: how unlikely the visemes are for these phones and after each other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>β (beta): the weight of the duration mismatch t&lt;sub&gt;s&lt;/sub&gt;: how far each viseme must be stretched or squeezed from its mean duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>γ (gamma): the weight of the discontinuity d: the jumps in c between one viseme&apos;s end and the next one&apos;s start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back-off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The back-off&apos;s discount for phone strings only contained in a member&apos;s string (not seen exactly with the viseme); 0 uses exact strings only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The paper&apos;s weights: α 0.699, β 0.3, γ 0.001, back-off 0.1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::AnimateTimeline</name>
    <message>
        <source>visemes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dynamic, eq 7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (forced)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::ClusterVisemes</name>
    <message numerus="yes">
        <source>Cluster into %n Visemes</source>
        <translation>
            <numerusform>Cluster into %n Viseme</numerusform>
            <numerusform>Cluster into %n Visemes</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>dv::CorpusEditor</name>
    <message>
        <source>Corpus</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import videos, audio and label files into the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Label Utterance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the selected utterance in the labelling editor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No project is open. Use File &gt; New or File &gt; Open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n utterance(s), %1 s, %2 phones</source>
        <translation>
            <numerusform>%n utterance, %1 s, %2 phones</numerusform>
            <numerusform>%n utterances, %1 s, %2 phones</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n synthetic (made by the sample-corpus generator)</source>
        <translation>
            <numerusform>%n synthetic (made by the sample-corpus generator)</numerusform>
            <numerusform>%n synthetic (made by the sample-corpus generator)</numerusform>
        </translation>
    </message>
    <message>
        <source>The project is empty. Import videos and label files with Import (Ctrl+I).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::CurveCommands</name>
    <message numerus="yes">
        <source>Move %n Key(s)</source>
        <translation>
            <numerusform>Move %n Key</numerusform>
            <numerusform>Move %n Keys</numerusform>
        </translation>
    </message>
    <message>
        <source>Move a Tangent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set In Tangents to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set Out Tangents to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set Tangents to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unify Tangents</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Insert a Key</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Delete %n Key(s)</source>
        <translation>
            <numerusform>Delete %n Key</numerusform>
            <numerusform>Delete %n Keys</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Paste %n Key(s)</source>
        <translation>
            <numerusform>Paste %n Key</numerusform>
            <numerusform>Paste %n Keys</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>dv::CurveExportIO</name>
    <message>
        <source>%1: no curve exporter writes this kind of file (is its plugin installed?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no curve format &quot;%1&quot; (is its plugin installed?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the %2 format needs the rig</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::CurveGraph</name>
    <message>
        <source>Spline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Linear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clamped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plateau</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flat</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stepped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stepped Next</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fixed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame Selection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Snap to Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keys land on whole frames while dragged (hold Ctrl to place them freely)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Insert Key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete Keys</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy Keys</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paste Keys</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select All Keys</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unify Tangents</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set the selected keys&apos; tangents to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Copied %n key(s)</source>
        <translation>
            <numerusform>Copied %n key</numerusform>
            <numerusform>Copied %n keys</numerusform>
        </translation>
    </message>
    <message>
        <source>There are no copied keys to paste</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None of the copied keys&apos; controls is in these curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tangents</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In Tangents</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Out Tangents</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Insert Key Here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame (%1)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::CurveTablePlugin</name>
    <message>
        <source>Curve table (JSON or CSV)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the sampling rate; default the rig&apos;s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>what a CSV file holds: the samples, or the keys as they are</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the curve-table exporter has no option &quot;%2&quot; (it has fps and csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a value of the option %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::ElanPlugin</name>
    <message>
        <source>not well-formed XML: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file is empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not an ELAN document: the root element is &lt;%1&gt;, not &lt;ANNOTATION_DOCUMENT&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time units &quot;%1&quot; are not supported (only milliseconds)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a TIME_SLOT without TIME_SLOT_ID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TIME_VALUE &quot;%1&quot; of time slot %2 is not a whole number of milliseconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a TIER without TIER_ID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotation %1 lacks TIME_SLOT_REF1 or TIME_SLOT_REF2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference annotation %1 lacks ANNOTATION_REF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference to annotation %1, which does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotation %1 refers to time slot %2, which does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ELAN annotation document</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be opened: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be written: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotation references nest more than 64 deep or form a cycle at %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotation %1 on tier &quot;%2&quot; ends (%3 ms) before or where it starts (%4 ms); it is left out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotation %1 on tier &quot;%2&quot; starts (%3 ms) before the one before it ends (%4 ms); it is left out</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::GestureTierTool</name>
    <message>
        <source>The gestures tier is read-only: gestures come from segmentation, and each one&apos;s label is the phones it overlaps.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gesture boundaries cannot be moved: gestures come from segmentation. Cut the gestures again (dvtool segment) to change them.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::GltfAnimPlugin</name>
    <message>
        <source>glTF morph-weight animation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>copy: the animation added to a copy of the rig&apos;s own file; new: a new file holding the rig&apos;s mesh (the default for a rig that has no file, such as the sample rig)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto: STEP when every key is a step, else CUBICSPLINE (exact); linear: sampled (Blender reads this one exactly at the frames)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the sampling rate for linear (and for step keys among cubic ones); default the rig&apos;s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>keep the animations already in the rig&apos;s file (copy mode)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: a glTF export needs the rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the glTF exporter has no option &quot;%2&quot; (it has mode, interpolation, fps and keepAnimations)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a value of the option %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>curves that drive no morph target: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::GraphEditor</name>
    <message>
        <source>Tick a control to show its curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a key to select it, drag across empty space to select several, Ctrl+click to insert one</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n key(s) selected</source>
        <translation>
            <numerusform>%n key selected</numerusform>
            <numerusform>%n keys selected</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: frame %2 (%3 s), value %4; tangents in %5, out %6</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::ImportDialog</name>
    <message>
        <source>Replace utterances that are already in the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skip videos that have no label file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import into %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose &amp;Folder...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose F&amp;iles...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a folder to import every utterance in it (clip.mp4, clip.wav and clip.TextGrid make the utterance &quot;clip&quot;), or the files of one utterance: a video, an optional WAV or FLAC file, and label files.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Utterance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Audio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import Folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Videos, audio and labels (*.mp4 *.m4v *.mov *.avi *.mkv *.webm *.mpg *.mpeg *.wav *.flac *.TextGrid *.phn *.wrd *.lab *.mlf *.segs *.align *.txt);;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>;;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import Files of One Utterance</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n tier(s) from a master label file</source>
        <translation>
            <numerusform>%n tier from a master label file</numerusform>
            <numerusform>%n tiers from a master label file</numerusform>
        </translation>
    </message>
    <message>
        <source>transcript %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(the video&apos;s own track)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n utterance(s) to import.</source>
        <translation>
            <numerusform>%n utterance to import.</numerusform>
            <numerusform>%n utterances to import.</numerusform>
        </translation>
    </message>
    <message>
        <source>Importing...</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Imported %n utterance(s)</source>
        <translation>
            <numerusform>Imported %n utterance</numerusform>
            <numerusform>Imported %n utterances</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, replaced %n</source>
        <translation>
            <numerusform>, replaced %n</numerusform>
            <numerusform>, replaced %n</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, skipped %n already in the project</source>
        <translation>
            <numerusform>, skipped %n already in the project</numerusform>
            <numerusform>, skipped %n already in the project</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n failed</source>
        <translation>
            <numerusform>, %n failed</numerusform>
            <numerusform>, %n failed</numerusform>
        </translation>
    </message>
    <message>
        <source> (cancelled)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::KneePlot</name>
    <message>
        <source>Click a k to cluster the gestures into that many visemes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>number of visemes k</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>knee k = %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>chosen k = %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dm (own median)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dn (nearest other)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>k = %1
Dm %2 (scaled %3)
Dn %4 (scaled %5)
Click to cluster into %1 visemes</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::LabelIO</name>
    <message>
        <source>Praat TextGrid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TIMIT phone labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TIMIT word labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HTK label file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HTK master label file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Festival segment file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GRID corpus word alignment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All label files (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: unknown label format (by its extension)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no label format &quot;%1&quot; (is its plugin installed?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the %1 plugin cannot read files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the %1 plugin cannot write files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Buckeye phone labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Buckeye word labels</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::LabellingEditor</name>
    <message>
        <source>Labelling</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The utterance being labelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Previous Frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play / Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next Frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play Selection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play the selection (Tab)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom In</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom Out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom to Selection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Snap to Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Put new and moved boundaries on video frame starts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Labels...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No project is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The project has no utterances yet. Import some in the corpus editor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This utterance has no video.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loading video...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The video %1 cannot be shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Labels of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tracked, flagged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tracked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show Gestures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the gestures of discovery run %1 under the tiers (read-only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The project has no gestures yet: cut them with &quot;dvtool segment&quot; or &quot;dvtool discover&quot;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::LandmarkView</name>
    <message>
        <source>No video frame</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::LandmarksEditor</name>
    <message>
        <source>Landmarks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> Frame </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Previous Annotated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to the previous annotated frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next Annotated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to the next annotated frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play / Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play the video with the tracked mesh over it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Place Mean Shape</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Put the model&apos;s mean shape (or a default mouth) on this frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy Nearest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy the annotation of the nearest annotated frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit AAM Here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit the appearance model to this frame, as a start to correct</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove Annotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove this frame&apos;s annotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Suggest Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Suggest frames to annotate, spread over utterances and mouth shapes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Track Utterance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Track this utterance with the appearance model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Track All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Track every utterance, on all cores</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mesh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the model&apos;s triangles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotated (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tracked, flagged (residual %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tracked (residual %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not annotated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1 · annotated (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1 · flagged, residual %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>suggested: %1, frame %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no annotated frame to copy yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy Nearest Annotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no appearance model yet: build one in the model editor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Place a shape first (Place Mean Shape), then fit from it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitted in %1 iterations, residual %2%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (looks wrong: correct it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Looking for frames worth annotating...</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) suggested in the Frames list</source>
        <translation>
            <numerusform>%n frame suggested in the Frames list</numerusform>
            <numerusform>%n frames suggested in the Frames list</numerusform>
        </translation>
    </message>
    <message>
        <source>Tracking...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No annotated frame after this one in %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No annotated frame before this one in %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracking cancelled; the previous tracks are kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Tracked %n frame(s), %1 flagged, %2 frames/s</source>
        <translation>
            <numerusform>Tracked %n frame, %1 flagged, %2 frames/s</numerusform>
            <numerusform>Tracked %n frames, %1 flagged, %2 frames/s</numerusform>
        </translation>
    </message>
    <message>
        <source>Tracking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Track...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the tracked points, flags, residuals and c as CSV or .pts files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export as dlib XML...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the image set&apos;s landmarks as one dlib/imglab XML file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export as .pts...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the image set&apos;s landmarks as .pts files, with the images, into a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no annotated image to copy yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracking is for utterances; an image set&apos;s images are fitted one by one (Fit AAM Here).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Images: %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 · annotated (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 · not annotated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>suggested: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No annotated image after this one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No annotated image before this one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Looking for images worth annotating...</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n image(s) suggested in the Frames list</source>
        <translation>
            <numerusform>%n image suggested in the Frames list</numerusform>
            <numerusform>%n images suggested in the Frames list</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n image(s) to %1 (parts 00-33 of the 34-point scheme)</source>
        <translation>
            <numerusform>Wrote %n image to %1 (parts 00-33 of the 34-point scheme)</numerusform>
            <numerusform>Wrote %n images to %1 (parts 00-33 of the 34-point scheme)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n .pts file(s) and the images to %1 (34 points: not iBUG-68)</source>
        <translation>
            <numerusform>Wrote %n .pts file and the images to %1 (34 points: not iBUG-68)</numerusform>
            <numerusform>Wrote %n .pts files and the images to %1 (34 points: not iBUG-68)</numerusform>
        </translation>
    </message>
    <message>
        <source>Export as dlib XML</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dlib/imglab XML (*.xml)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export as .pts files into a folder</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::MainWindow</name>
    <message>
        <source>History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;nothing done&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Some plugins were not loaded: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New Project...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open Project...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Close Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Editors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 editor (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About DV Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DV Studio projects (*.dvproj);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DV Studio projects (*.dvproj)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DV Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — DV Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About DV Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;DV Studio %1&lt;/h3&gt;&lt;p&gt;Dynamic visemes from speech video, and speech animation from dynamic visemes, after Taylor, Mahler, Theobald and Matthews, &lt;i&gt;Dynamic Units of Visual Speech&lt;/i&gt; (SCA 2012).&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New Project from &amp;Sample Corpus...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New Project from Sample Corpus</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 already exists; choose another name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Making the synthetic sample corpus...</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Cancelled: the project holds the %n utterance(s) imported before that</source>
        <translation>
            <numerusform>Cancelled: the project holds the %n utterance imported before that</numerusform>
            <numerusform>Cancelled: the project holds the %n utterances imported before that</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Made %n synthetic utterance(s) in %1</source>
        <translation>
            <numerusform>Made %n synthetic utterance in %1</numerusform>
            <numerusform>Made %n synthetic utterances in %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>dv::MayaAnimPlugin</name>
    <message>
        <source>Maya animation curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the blendShape node the weights belong to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the Maya version written in the header</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the Maya .anim exporter has no option &quot;%2&quot; (it has node and mayaVersion)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a Maya node name</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::MergeVisemes</name>
    <message>
        <source>Merge %1 into %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::ModelEditor</name>
    <message>
        <source>&amp;Build Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset to Mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The shape modes keep this much of the shape variance (the paper: 95%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each appearance segment keeps this much of its variance (the paper: 95%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dimension of c, the combined parameters of each frame (the paper: 20)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resolution levels for fitting: more levels find the face from further away</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Build settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shape variance:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Appearance variance:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Combined modes (c):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pyramid levels:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Variance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cumulative</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Mode explorer&lt;/b&gt;: the model instance for the modes&apos; values, live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No project is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n annotated frame(s) in the project.</source>
        <translation>
            <numerusform>%n annotated frame in the project.</numerusform>
            <numerusform>%n annotated frames in the project.</numerusform>
        </translation>
    </message>
    <message>
        <source>Annotate at least 3 frames in the landmarks editor to build a model.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shape</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>inner mouth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>face</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>combined</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No model yet: build one from the annotated frames.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shape %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inner mouth %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Face %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Combined c%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standard deviations of this mode, from -3 to +3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 sd</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Building the appearance model...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Building the model was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Built the appearance model.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Width in pixels of the mean-shape mesh the appearance is sampled on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference width:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The stored model cannot be used.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The stored model cannot be used: build it again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A band outside the jaw line that the appearance covers too, as a share of each jaw point&apos;s distance from the mouth. Automatic: 35% from video frames only, none when photos are among the training images</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jaw rim:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::MoveBoundary</name>
    <message>
        <source>Move Boundary</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::MoveGestureToViseme</name>
    <message>
        <source>Move Gesture to %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::MoveLandmarks</name>
    <message>
        <source>Move Landmarks</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::PhoneStrip</name>
    <message>
        <source>Choose a member to see its phones</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::Playback</name>
    <message>
        <source>No audio output device: playing without sound</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The audio device refused to play (%1): playing without sound</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::PluginManager</name>
    <message>
        <source>not a Qt plugin, or built with another Qt version (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>implements the interface &quot;%1&quot;, which this DV Studio does not know</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>was built for version %1 of the label-format plugin interface; this DV Studio provides version %2. Rebuild the plugin against this version of DV Studio.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot be loaded: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>declares the label-format interface but does not implement it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>provides the format &quot;%1&quot;, which an earlier plugin already provides</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>was built for version %1 of the curve-exporter plugin interface; this DV Studio provides version %2. Rebuild the plugin against this version of DV Studio.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>declares the curve-exporter interface but does not implement it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>provides the curve format &quot;%1&quot;, which an earlier plugin already provides</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::ProjectDocument</name>
    <message>
        <source>%1 is running: wait for it to finish, or cancel it, before editing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is running already.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::RecentFiles</name>
    <message>
        <source>No recent projects</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Clear List</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::RemoveBoundary</name>
    <message>
        <source>Remove Boundary</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::RenameInterval</name>
    <message>
        <source>Rename Interval</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::RenameViseme</name>
    <message>
        <source>Rename %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::ResidualPlot</name>
    <message>
        <source>Not tracked yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fit residual</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::RigControls</name>
    <message>
        <source>Filter controls</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset to neutral</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Put every control back to its neutral value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 to %3, neutral %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No controls</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n control(s)</source>
        <translation>
            <numerusform>%n control</numerusform>
            <numerusform>%n controls</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n control(s)</source>
        <translation>
            <numerusform>%1 of %n control</numerusform>
            <numerusform>%1 of %n controls</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>dv::RigEditor</name>
    <message>
        <source>&amp;Import Rig...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add &amp;Sample Rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pick on Mesh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear Point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Fit Mapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pla&amp;y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spea&amp;k on Rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rigs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Landmark Vertices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click the mesh to mark the vertex of the selected point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Geometric Mapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit the mapping from the AAM to this rig&apos;s controls and fill its viseme curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Viseme:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type a sentence to play on the rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import Rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rigs (*.gltf *.glb *.vrm *.obj);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sto&amp;p</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No project is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1 (%n controls)</source>
        <translation>
            <numerusform>%1 (%n control)</numerusform>
            <numerusform>%1 (%n controls)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 vertices in %n parts</source>
        <translation>
            <numerusform>%1 vertices in %n part</numerusform>
            <numerusform>%1 vertices in %n parts</numerusform>
        </translation>
    </message>
    <message>
        <source>This project has no rig yet: import one, or add the sample rig.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rig %1 cannot be shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not marked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>part %1, vertex %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vertex %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1. %2 — %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a landmark point first, then click the mesh.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V%1 (edited)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No viseme model yet: the rig has no viseme curves to edit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This rig has no curves for viseme model version %1: fit the mapping to fill them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This rig has no curves for viseme V%1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Viseme model version %1: %n visemes with curves.</source>
        <translation>
            <numerusform>Viseme model version %1: %n viseme with curves.</numerusform>
            <numerusform>Viseme model version %1: %n visemes with curves.</numerusform>
        </translation>
    </message>
    <message>
        <source>Nothing to play: this rig has no viseme curves, and no sentence was spoken.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the viseme model...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the viseme model was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sentence can be played yet: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type a sentence first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No folder for the spoken audio: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speaking the sentence...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speaking was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot;: %2 s of curves for the rig; Play plays it with its sound.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rig from %1 was not stored (see the message).</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Imported &apos;%1&apos;: %n controls; mark its landmark vertices next.</source>
        <translation>
            <numerusform>Imported &apos;%1&apos;: %n control; mark its landmark vertices next.</numerusform>
            <numerusform>Imported &apos;%1&apos;: %n controls; mark its landmark vertices next.</numerusform>
        </translation>
    </message>
    <message>
        <source>Added the sample rig &apos;%1&apos; with its 34 landmark vertices marked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitting the geometric mapping...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitting the mapping was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Fitted on %1 training frames.
Landmark RMS: median %2, p95 %3
(mouth widths).
%4 ms per frame.
Curves filled for %n visemes,
%5 edited ones kept.</source>
        <translation>
            <numerusform>Fitted on %1 training frames.
Landmark RMS: median %2, p95 %3
(mouth widths).
%4 ms per frame.
Curves filled for %n viseme,
%5 edited ones kept.</numerusform>
            <numerusform>Fitted on %1 training frames.
Landmark RMS: median %2, p95 %3
(mouth widths).
%4 ms per frame.
Curves filled for %n visemes,
%5 edited ones kept.</numerusform>
        </translation>
    </message>
    <message>
        <source>The 3D view needs OpenGL, which this display platform does not have.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::SampleCorpusDialog</name>
    <message>
        <source>New Project from Sample Corpus</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sample corpus is &lt;b&gt;synthetic&lt;/b&gt;: a rendered talking mouth speaking Harvard sentences with Festival&apos;s voice, with the true landmarks and articulation of every frame. It is for trying the studio and testing the pipeline; no person was recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About 3 seconds of speech each; 100 sentences take well under a minute to make</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The same seed makes the same corpus</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>320 × 240</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>640 × 480</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Project file:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Sentences:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;eed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Frame size:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Create</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DV Studio projects (*.dvproj)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::SetCorrespondence</name>
    <message>
        <source>Mark Landmark Vertex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear Landmark Vertex</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::SplitViseme</name>
    <message>
        <source>Split %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::TierEditTool</name>
    <message>
        <source>Select a tier first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tier &quot;%1&quot; is a point tier; boundaries belong to interval tiers.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is already a boundary at %1 s on tier &quot;%2&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a boundary first: click it, or use Shift+Left/Right.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The boundary cannot move past its neighbours.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select an interval first.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::TimelineRow</name>
    <message>
        <source>seconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>waveform</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::TimelineView</name>
    <message>
        <source>No utterance selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This utterance has no tiers: import a label file for it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select an interval first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gesture %1 of %2 (discovery run %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Frames %1 to %2: %n frame(s), %3 s</source>
        <translation>
            <numerusform>Frames %1 to %2: %n frame, %3 s</numerusform>
            <numerusform>Frames %1 to %2: %n frames, %3 s</numerusform>
        </translation>
    </message>
    <message>
        <source>Overlaps no labelled phone</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Phones: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flagged frames %1: interpolated before cutting, no boundary beside them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Has flagged frames: interpolated before cutting, no boundary beside them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gestures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>run %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Discovery run %1 has no gestures for this utterance: it was not tracked, or too short, when the run was made.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::TrackExportDialog</name>
    <message>
        <source>This utterance (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every tracked utterance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV: frame, time, flags, residual, 34 points, c</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>.pts files, one per frame (iBUG style)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Format:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Utterances:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write to:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Track as CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folder for the .pts files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Say where to write the track.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n tracked frame(s) of %1 utterance(s) to %2</source>
        <translation>
            <numerusform>Wrote %n tracked frame of %1 utterance(s) to %2</numerusform>
            <numerusform>Wrote %n tracked frames of %1 utterance(s) to %2</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>dv::TrajectoryPlot</name>
    <message>
        <source>No trajectory yet</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::UtteranceTableModel</name>
    <message>
        <source>Video: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Audio: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Synthetic: made by the sample-corpus generator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no phones tier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>labelled (synthetic)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>labelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Utterance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Words</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Phones</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Annotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2 flagged)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>tracked, %n frame(s) to check</source>
        <translation>
            <numerusform>tracked, %n frame to check</numerusform>
            <numerusform>tracked, %n frames to check</numerusform>
        </translation>
    </message>
    <message>
        <source>tracked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Annotated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracked</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::VideoView</name>
    <message>
        <source>No video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1  ·  %2 s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::VisemeCharts</name>
    <message>
        <source>Choose a viseme to see the phone strings of its gestures.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Phone:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The phone whose occurrences are counted in each viseme (the paper&apos;s figure 6 shows /sh/ and /d/)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>viseme</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gestures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a bar to show that viseme</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>phones spanned by a gesture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>% of gestures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No viseme shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(no phones)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;%1&lt;/b&gt;: %n gesture(s) with %2 different phone strings</source>
        <translation>
            <numerusform>&lt;b&gt;%1&lt;/b&gt;: %n gesture with %2 different phone strings</numerusform>
            <numerusform>&lt;b&gt;%1&lt;/b&gt;: %n gestures with %2 different phone strings</numerusform>
        </translation>
    </message>
    <message>
        <source>; the %1 most frequent shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No viseme model.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>/%1/ is spanned by %n gesture(s), in %2 of the %3 visemes</source>
        <translation>
            <numerusform>/%1/ is spanned by %n gesture, in %2 of the %3 visemes</numerusform>
            <numerusform>/%1/ is spanned by %n gestures, in %2 of the %3 visemes</numerusform>
        </translation>
    </message>
    <message>
        <source>; most of them in %1 (%2%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A phone spread over many visemes looks different in different contexts (§4.5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1+</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1% of the %2 gestures span two or more phones (the paper: over 90%). Highlighted: two or more.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::VisemeGrid</name>
    <message>
        <source>no picture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No visemes</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::VisemesEditor</name>
    <message>
        <source>Visemes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Discover Visemes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Cluster</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Rename</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Play Member</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With context</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model version: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The viseme model in use; choosing another is an undoable step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose Viseme Model Version %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Merge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Merge the two selected visemes into the one with the lower number (Ctrl+click selects a second viseme)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Split</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Split the selected viseme in two by re-clustering its gestures (2-means)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Discovery</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sweep&apos;s smallest number of visemes (the paper: 40)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The step of k (the paper: 5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>in steps of</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sweep k from:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kNN graph + METIS (the paper&apos;s graph method)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>k-means++ (baseline)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clustering:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Segment, compute the super-features, sweep k and cluster at the knee, in the background (as &apos;dvtool discover&apos;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of visemes (figure 5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cluster into</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Any number of visemes, also one the sweep did not measure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>visemes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Visemes: each one&apos;s median gesture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a name for this viseme</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Utterance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Phones</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The gestures of the viseme; the median gesture in bold. Double-click plays one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play the selected gesture from its own video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move to:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The viseme the selected gesture goes to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the selected gesture to that viseme</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Members</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Phone Strings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The phone strings the viseme&apos;s gestures span, with their counts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spread (fig. 6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One phone&apos;s spread over the visemes, like the paper&apos;s figure 6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Span (fig. 7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many phones a gesture spans, like the paper&apos;s figure 7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a member to see it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>V%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 “%2”</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1: %n visemes by %2, discovery run %3</source>
        <translation>
            <numerusform>%1: %n viseme by %2, discovery run %3</numerusform>
            <numerusform>%1: %n visemes by %2, discovery run %3</numerusform>
        </translation>
    </message>
    <message>
        <source>No project is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;The current viseme model cannot be used.&lt;/b&gt; %1&lt;br&gt;Choose another version in the toolbar, or discover the visemes again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;No viseme model version is current.&lt;/b&gt; Choose one in the toolbar, or discover the visemes again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;This project has no dynamic visemes yet.&lt;/b&gt;&lt;/p&gt;&lt;p&gt;Discovery cuts every tracked utterance into visual gestures at the minima of the speed of its AAM parameters (§4.2), trains a background HMM and computes each gesture&apos;s super-feature (§4.3), sweeps the number of visemes k, and clusters the gestures at the knee of the sweep (§4.4). It runs in the background and can be cancelled; on the command line it is &lt;tt&gt;dvtool discover PROJECT&lt;/tt&gt;.&lt;/p&gt;&lt;p&gt;The utterances must be tracked first: build an appearance model in the Model editor and track in the Landmarks editor.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sweep of k is stored for this discovery run. Run &apos;dvtool cluster PROJECT --sweep 40:600:5&apos;, or discover again, to see the knee.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Current model: k = %1 by %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n gesture(s)</source>
        <translation>
            <numerusform>%n gesture</numerusform>
            <numerusform>%n gestures</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n visemes of %1 gestures.</source>
        <translation>
            <numerusform>%n viseme of %1 gestures.</numerusform>
            <numerusform>%n visemes of %1 gestures.</numerusform>
        </translation>
    </message>
    <message>
        <source>Click one to see its members; Ctrl+click a second to merge them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a viseme in the grid.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;%1&lt;/b&gt;: %n gesture(s)</source>
        <translation>
            <numerusform>&lt;b&gt;%1&lt;/b&gt;: %n gesture</numerusform>
            <numerusform>&lt;b&gt;%1&lt;/b&gt;: %n gestures</numerusform>
        </translation>
    </message>
    <message>
        <source>, %1 ± %2 frames (%3 to %4, median %5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pr(phone | viseme): %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1–%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The median gesture: the viseme&apos;s thumbnail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The utterance %1 is no longer in the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has no video</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Clustering the gestures into %n visemes...</source>
        <translation>
            <numerusform>Clustering the gestures into %n viseme...</numerusform>
            <numerusform>Clustering the gestures into %n visemes...</numerusform>
        </translation>
    </message>
    <message>
        <source>Clustering was cancelled; nothing was stored.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Clustered into %n visemes: model version %1, now the current one.</source>
        <translation>
            <numerusform>Clustered into %n viseme: model version %1, now the current one.</numerusform>
            <numerusform>Clustered into %n visemes: model version %1, now the current one.</numerusform>
        </translation>
    </message>
    <message>
        <source>Discovering the visemes...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Discovery was cancelled; the steps it finished are kept, the rest was not stored.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Discover Visemes</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Discovered %1 gestures and clustered them into %n visemes at the knee.</source>
        <translation>
            <numerusform>Discovered %1 gestures and clustered them into %n viseme at the knee.</numerusform>
            <numerusform>Discovered %1 gestures and clustered them into %n visemes at the knee.</numerusform>
        </translation>
    </message>
    <message>
        <source>Play a moment of the utterance before and after the gesture too</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>(%n empty, not shown.)</source>
        <translation>
            <numerusform>(%n empty, not shown.)</numerusform>
            <numerusform>(%n empty, not shown.)</numerusform>
        </translation>
    </message>
    <message>
        <source>The sweep&apos;s largest number of visemes (the paper: 600). The default range ends where visemes would hold 4 gestures on average; a range you type ends below the number of gestures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sweep&apos;s knee: k = %1 (Kneedle on Dm, or on Dn when Dm has none).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dv::VisemesFacet</name>
    <message>
        <source>The appearance model %1 cannot draw the visemes: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dvtool</name>
    <message>
        <source>Try &apos;dvtool %1 --help&apos; for more information.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--%1 needs a number, not &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show this help and exit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Usage: dvtool COMMAND [OPTIONS] [ARGUMENTS]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The command line of DV Studio: create and inspect projects, import videos and phone labels, and export labels, the same steps the studio runs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Commands:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Options:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the version and exit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run &apos;dvtool COMMAND --help&apos; for the options of a command.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Usage: dvtool %1 [OPTIONS] %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dvtool: no command &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dvtool: unknown option &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Try &apos;dvtool --help&apos; for the list of commands.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown option &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--%1 takes no value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--%1 needs a value (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an argument</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>missing %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--out FILE is required</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot tell the format from &apos;%1&apos;; give --format</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown format &apos;%1&apos; (known: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has no utterance &apos;%2&apos; (it has: %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>utterance &apos;%1&apos; has no tiers to export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>read, write</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>write</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (plugin)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plugin folders:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No plugins found.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>loaded   %1 %2 (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>refused  %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export the labels of an utterance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writes the tiers of UTTERANCE to FILE. TextGrid and ELAN files take every tier; the other formats hold one tier, the phones tier unless --tier says otherwise (the words tier for .wrd and .align). The file is replaced only once it has been written completely.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file to write (required)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The tier to write, for one-tier formats</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List the label formats this installation reads and writes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lists the label formats built in and those added by plugins.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List the plugins found, and why any were refused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lists the plugin folders searched (DV_PLUGIN_PATH first, then the installation&apos;s) and each plugin found. Exits with status 1 when a plugin was refused.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Created %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no videos or label files to import</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give either one folder or the files of one utterance, not both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--name applies to the import of one utterance, not a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1: imported %n utterance(s)</source>
        <translation>
            <numerusform>%1: imported %n utterance</numerusform>
            <numerusform>%1: imported %n utterances</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, replaced %n</source>
        <translation>
            <numerusform>, replaced %n</numerusform>
            <numerusform>, replaced %n</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, skipped %n already present (use --replace to re-import)</source>
        <translation>
            <numerusform>, skipped %n already present (use --replace to re-import)</numerusform>
            <numerusform>, skipped %n already present (use --replace to re-import)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n failed</source>
        <translation>
            <numerusform>, %n failed</numerusform>
            <numerusform>, %n failed</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>interrupted; the %n utterance(s) imported before are kept</source>
        <translation>
            <numerusform>interrupted; the %n utterance imported before is kept</numerusform>
            <numerusform>interrupted; the %n utterances imported before are kept</numerusform>
        </translation>
    </message>
    <message>
        <source>name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>phones</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create an empty project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Creates the project file PROJECT (conventionally ending in .dvproj). A project is one SQLite file that refers to media by paths relative to itself and holds labels, landmarks, models and results.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replace PROJECT if it is already a project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import videos, audio and phone labels into a project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name of the utterance (one utterance only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re-import utterances that are already in the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fail for a video that has no label file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample rate of TIMIT .phn/.wrd offsets (default 16000)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print a project&apos;s summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prints what PROJECT holds: utterances, duration, frames and frame rates, words and phones. Opens the project read-only, so it works while the studio has it open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print JSON, with every utterance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List the utterances too</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>warning: --%1 applies only with --from-sample</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--sentences needs a positive whole number, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--seed needs a whole number, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--size needs WIDTHxHEIGHT, e.g. 320x240, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--speech is auto, festival or shipped, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--threads needs a positive whole number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many utterances (default 20)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed of every random choice (default 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame size in pixels (default 320x240)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skip rendering and audio: labels and ground truth only (fast; for scale tests)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Who speaks: Festival when installed (auto), Festival or fail, or the shipped labels without audio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Worker threads (default: one per core)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the sample corpus was made in %1 but not all of it was imported</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Imported %n synthetic utterance(s) from %1</source>
        <translation>
            <numerusform>Imported %n synthetic utterance from %1</numerusform>
            <numerusform>Imported %n synthetic utterances from %1</numerusform>
        </translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fill the project with the synthetic sample corpus, made in PROJECT-sample/ beside it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--out DIR is required</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Made %n synthetic utterance(s), %1 s, %2 frames, in %3</source>
        <translation>
            <numerusform>Made %n synthetic utterance, %1 s, %2 frames, in %3</numerusform>
            <numerusform>Made %n synthetic utterances, %1 s, %2 frames, in %3</numerusform>
        </translation>
    </message>
    <message>
        <source>interrupted; the utterances finished so far are in %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--out FILE.png is required</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot be written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote %1 (%2x%3); the faces are synthetic</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Wrote the phones of %n sentence(s) to %1</source>
        <translation>
            <numerusform>Wrote the phones of %n sentence to %1</numerusform>
            <numerusform>Wrote the phones of %n sentences to %1</numerusform>
        </translation>
    </message>
    <message>
        <source>The folder to write (required)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make the synthetic sample corpus (video, audio, labels, ground truth)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Makes a synthetic corpus of a talking mouth with full ground truth: for each utterance a frontal lower-face video at 30000/1001 fps, Festival&apos;s speech, a TextGrid with words and phones, and the 34 landmarks and articulatory parameters of every frame. The sentences are the Harvard sentences. The same seed always makes the same corpus. Nothing in it is a recording of a person.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Comma-separated phones to show (default aa,m,uw,f: open vowel, closure, rounded vowel, f)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The image to write (required)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Draw a contact sheet of sample-corpus frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Renders one sample-corpus frame for each of the given phones, where the phone is most typical, with captions, into one image: a quick look at what the synthetic mouth does.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Have Festival speak the built-in sentences and write their phone labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runs Festival on the built-in sentences and writes the phones and words with their times in the format of tests/data/sample/festival-phones.txt, which is how that file is made.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only the first N sentences</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dvtool %1: no subcommand &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--%1 needs a positive whole number, not &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Annotated %n frame(s) from the sample corpus&apos;s ground truth (standing in for a person&apos;s clicks)</source>
        <translation>
            <numerusform>Annotated %n frame from the sample corpus&apos;s ground truth (standing in for a person&apos;s clicks)</numerusform>
            <numerusform>Annotated %n frames from the sample corpus&apos;s ground truth (standing in for a person&apos;s clicks)</numerusform>
        </translation>
    </message>
    <message>
        <source>give .pts files or a folder of them, or --ground-truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--utterance and --frame apply to one file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the project has no utterance &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: utterance &apos;%2&apos; has no frame %3 (it has %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Imported %n landmark file(s)</source>
        <translation>
            <numerusform>Imported %n landmark file</numerusform>
            <numerusform>Imported %n landmark files</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: cannot be created</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n landmark file(s) to %1</source>
        <translation>
            <numerusform>Wrote %n landmark file to %1</numerusform>
            <numerusform>Wrote %n landmark files to %1</numerusform>
        </translation>
    </message>
    <message>
        <source>--%1 needs a fraction such as 0.95 or 95, not &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Built model %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--png DIR is required</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the project has no appearance model; build one with &apos;dvtool aam build&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n picture(s) of the modes of model %1 to %2</source>
        <translation>
            <numerusform>Wrote %n picture of the modes of model %1 to %2</numerusform>
            <numerusform>Wrote %n pictures of the modes of model %1 to %2</numerusform>
        </translation>
    </message>
    <message>
        <source>the project has no utterance &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tracked with model %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>interrupted; nothing of this run was stored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import landmark annotations (.pts files, or the sample corpus&apos;s ground truth)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Imports landmark files into the project: files named UTTERANCE_FRAME.pts (as &apos;landmarks export&apos; writes them), or one file with --utterance and --frame. Files in the 34-point lips-and-jaw scheme are taken as they are; iBUG-68 files (300-W markup) are converted (the lips are points 48-67, the jaw is resampled evenly from points 1-15). With --ground-truth, frames of the synthetic sample corpus are annotated from its true landmarks instead, spread over utterances and mouth shapes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The utterance of a single file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The frame of a single file (from 0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Annotate sample-corpus frames from their ground truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many frames, with --ground-truth (default 30)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export landmark annotations as .pts files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writes every landmark annotation of the project (or of one utterance) to DIR as UTTERANCE_FRAME.pts in the 34-point scheme.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only this utterance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Suggest frames to annotate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lists frames worth annotating by hand, spread over the utterances and over the mouth&apos;s appearance, one &apos;UTTERANCE FRAME&apos; per line.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many (default 20)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shape variance to keep (default 0.95)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Appearance variance to keep per segment (default 0.95)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dimension of c (default 20)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resolution levels for fitting (default 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Draw pictures of the model&apos;s modes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writes one picture per mode (shape, inner-mouth appearance, face appearance, combined) of the newest model: the mode at minus two standard deviations, the mean, and plus two.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many modes of each kind (default 3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Track utterances with the appearance model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tracked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flagged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the file name does not give the utterance and frame (UTTERANCE_FRAME.pts); give --utterance and --frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Width in pixels of the mean-shape mesh the appearance is sampled on (default 120)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fits the newest model to every frame of every utterance with video (or of the one given by --utterance), frame after frame from the nearest annotated frame, on all cores, and stores shape, c and residual per frame. Frames whose fit looks wrong are flagged.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Against the sample corpus&apos;s ground truth: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>note: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--%1 needs a whole number of at least %2, not &apos;%3&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--cut-at is &apos;minima&apos; or &apos;extrema&apos;, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--method is &apos;graph&apos; or &apos;kmeans&apos;, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--sweep needs FIRST:LAST:STEP such as 40:600:5, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote the knee plot to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>interrupted; nothing of this step was stored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Segmented: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Super-features: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give either --k K or --sweep FIRST:LAST:STEP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sweep: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Knee: k = %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clustered: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sweep ends at k = %1, below the %2 gestures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Viseme model version %1 is now the current one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The project has no viseme model yet; make one with &apos;dvtool cluster --k K&apos; or &apos;dvtool discover&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>version %1: %2 visemes by %3 from discovery run %4 (%5); %6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;minima&apos; of speed (default) or every &apos;extrema&apos; (minima and maxima)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gaussian sigma smoothing the speed (default 1/30 s; 0: none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shortest gesture in frames (default 3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAP weight of the background means (default 10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baum-Welch re-estimations at most (default 20)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The discovery run (default: the newest)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With a sweep: write the knee plot (Dm, Dn against k) as PNG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With a sweep: write the knee plot as SVG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;graph&apos; (kNN graph + METIS, default) or &apos;kmeans&apos; (k-means++)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cut the tracked utterances into visual gestures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cuts every utterance&apos;s track of the newest appearance model into gestures at the minima of the smoothed speed |dc/dt| (§4.2), with flagged frames interpolated and never cut at, and stores them as a new discovery run. Prints the number of gestures, their mean length in frames and the share spanning two or more phones.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Train the gesture background HMM and compute each gesture&apos;s super-feature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trains the 3-state left-to-right background HMM on [c, dc, ddc] of every gesture of a discovery run by Baum-Welch, MAP-adapts its means to each gesture and stores the adapted means minus the background means (180-D for a 20-D c) with the run, and the HMM as a model (§4.3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cluster the super-features into dynamic visemes, or sweep k and find the knee</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Number of visemes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sweep k over this range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With --sweep: print k, Dm and Dn per k, tab-separated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List the viseme model versions, show the current one, or choose another</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print JSON</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make version N the current one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Segment, compute super-features, sweep k and cluster at the knee, in one go</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runs segment, superfeatures, cluster --sweep and cluster --k at the knee on a tracked project, with the defaults of each, and prints each step&apos;s report.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sweep %1: k = %2 to %3 in steps of %4 by %5 over discovery run %6; knee k = %7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With --k, partitions the kNN similarity graph of the run&apos;s super-features into K visemes with METIS (or k-means++), prints Dm, Dn and phone-context purity, and stores the viseme model as the project&apos;s new current version. With --sweep (the paper: 40:600:5), measures Dm and Dn for every k of the range, prints the knee (Kneedle) (§4.4) and stores the sweep for the studio&apos;s knee plot.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lists every stored viseme model version (the current one marked with *) and every stored sweep of k. With --json, also the current model: per viseme its name, members, duration, median gesture and phone strings. With --current N, makes version N the current one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>number of visemes k</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dm (own median)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dn (nearest other)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>knee k = %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Graph method: the largest viseme may hold X times the mean size (default %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sweep&apos;s range (default 40:600:5, ended at a quarter of the gesture count)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight of -log Pr(V|P) in eq 7 (default 0.699)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight of the duration mismatch (default 0.3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight of the discontinuity (default 0.001)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give exactly one of --text, --labels, --utterance and --held-out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give --out FILE (.csv or .json) and/or --video FILE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--fps must be above 0 and at most 1000</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--out names a .csv or a .json file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Utterance &quot;%1&quot;: %2 of discovery</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>held out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>part</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 phones, %2 visemes: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cost %1 (-log Pr %2, duration %3, discontinuity %4); %5 alternatives</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 frames at %2; bilabials closed: dynamic %3 of %4, static %5 of %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote c(t) to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote %1 frames (dynamic visemes left, static baseline right)%2 to %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> with audio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote viseme model %1 (%2 visemes, %3 gestures) with its median gestures to %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the current viseme model with its median gestures to a file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writes the viseme library synthesis searches (the model, its phone strings and bigrams, and each viseme&apos;s median gesture as c(t)) as one checksummed archive, for exchange and test fixtures.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speak this text with Festival and animate it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Animate the phones tier of a label file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Animate the phones of a corpus utterance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Animate the N-th utterance held out of discovery (1-based)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame rate of the output (24, 25, 29.97, 30, 60, ...; default: the corpus&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write c(t) as CSV (frame, time, c1..) or JSON (with phones, visemes, costs, alternatives)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the static baseline&apos;s c(t) as CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Render the AAM faces (dynamic visemes and static baseline) to a video, with the audio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Audio for the video (default: Festival&apos;s for --text, the utterance&apos;s own for --utterance)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runner-up sequences to keep (default 5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Animate phones with dynamic visemes (and the static baseline)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finds the lowest-cost sequence of the project&apos;s current dynamic visemes for the phones (eq 7-8), places it (eq 9), concatenates the visemes&apos; median gestures with blended joins, and writes c(t) at the frame rate asked for; optionally a video of the AAM face with the audio. Prints the chosen visemes, their cost and the bilabial closures of both methods.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training sentences re-synthesised from their known visemes (default 50)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Held-out sentences to animate (default: all)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print JSON, with every sentence&apos;s scores</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The paper&apos;s objective evaluation (Table 2) for dynamic visemes and the static baseline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compares generated c(t) with the tracked c(t): training sentences re-synthesised from their own viseme sequence, held-out sentences (see &apos;dvtool discover --hold-out&apos;) through the search. Prints the RMS error&apos;s mean and standard deviation over sentences for both methods, bilabial-closure recall, and the largest jumps at viseme joins against the tracked data&apos;s speed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--hold-out takes a number of utterances, not &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave N tracked utterances, spread evenly, out of discovery, for &apos;dvtool evaluate&apos; (the paper held out 50)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Typed text, spoken by Festival for its phones</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A label file with a phones tier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An utterance of the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The N-th utterance held out of discovery (from 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Formats and their options (--option KEY=VALUE):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
  (no curve-exporter plugins were found; see &apos;dvtool plugins&apos;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give --out FILE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--option takes KEY=VALUE, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no curve format writes &apos;%1&apos;; give --format (see &apos;dvtool export --help&apos;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this format does not sample frames; --fps applies to glTF (linear) and the tables</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 phones, %2 visemes: %3 curves of rig &apos;%4&apos; with %5 keys over %6 s, written to %7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rig (needed when the project has several)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>anim (Maya), gltf or glb (glTF 2.0), json or csv (tables); default: by --out&apos;s extension</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file to write</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame rate of sampled output (tables, LINEAR glTF; default: the rig&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An exporter&apos;s own option, such as interpolation=linear for glTF (repeatable; listed below)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export a sentence as curves for a rig (Maya .anim, glTF, JSON, CSV)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Animates the phones with the project&apos;s current dynamic visemes (eq 7-9), concatenates the rig&apos;s curves of each chosen viseme exactly as the visemes&apos; gestures are concatenated, and writes one curve per control with its keys; no frames are baked unless the format samples them. The rig&apos;s per-viseme curves come from &apos;dvtool rig map&apos; or from the Rig editor. The formats come from plugins: see &apos;dvtool plugins&apos;.

</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--fps needs a frame rate above 0, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give either a rig FILE or --sample-rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Imported the sample rig as &apos;%1&apos;: %2 controls (ARKit names), %3 vertices, the 34 landmark vertices marked; it reproduces the synthetic sample mouth to %4% of the mouth width (RMS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Imported rig &apos;%1&apos; (%2): %n control(s), %3 part(s), %4 vertices, %5 triangles, read in %6 ms</source>
        <translation>
            <numerusform>Imported rig &apos;%1&apos; (%2): %n control, %3 part(s), %4 vertices, %5 triangles, read in %6 ms</numerusform>
            <numerusform>Imported rig &apos;%1&apos; (%2): %n controls, %3 part(s), %4 vertices, %5 triangles, read in %6 ms</numerusform>
        </translation>
    </message>
    <message>
        <source>The project has no rigs; add one with &apos;dvtool rig import&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>name	format	controls	parts	vertices	fps	source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rig &apos;%1&apos;: %2 landmark vertices marked, %3 of 34 now set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--smoothness, --prior and --frames must not be negative</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import a character rig (glTF, GLB, VRM, or an OBJ set)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reads a rig, a neutral mesh with named blendshape controls, and stores it in the project. glTF 2.0 (.gltf, .glb) and VRM (.vrm) files give their morph targets, named by the mesh&apos;s or the primitive&apos;s extras.targetNames; targets of the same name share one control. For an .obj, the file is the neutral mesh and every other .obj in its folder is a target with the same vertices, named by its file name. Files that require an extension DV Studio does not decode (such as EXT_meshopt_compression or KHR_draco_mesh_compression) are refused.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rig&apos;s name in the project (default: the file&apos;s name)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import DV Studio&apos;s sample rig instead of a file: a lower face with ARKit-named controls, made for the synthetic sample corpus, its landmark vertices already marked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rig&apos;s frame rate, for exports counted in frames (default 25)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List the project&apos;s rigs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prints one line per rig: its name, format, controls, mesh parts, vertices, frame rate and the file it came from, separated by tabs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark which rig vertices stand for the 34 landmarks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reads FILE, one &quot;point,part,vertex&quot; line per landmark (point 0-33 in the lips-and-jaw scheme&apos;s order; part and vertex index the rig&apos;s mesh parts and their vertices, as the Rig editor shows them), and marks those vertices on the rig. A header line starting with &quot;point&quot; and lines starting with # are skipped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit the rig&apos;s geometric mapping and fill its per-viseme curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fits the mapping from the AAM&apos;s shape to the rig&apos;s controls (Ceres, bounded least squares with a smoothness term and a small prior toward rest) on the current viseme model&apos;s training sentences, stores it, and fills the rig&apos;s curves of every viseme from its median gesture. Curves edited by hand are kept unless --replace-edited. Prints the residuals: per frame and per landmark, in mouth widths, and the time per frame.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight of the change from the frame before (default 1e-4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight of the pull toward rest (default 1e-6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training frames to fit on, spread over the sentences (default 2000; 0: all)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also refill curves edited by hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit the example-based mapping instead, from posed frames: a CSV file with the header utterance,frame,&lt;control&gt;,... (controls not named rest at neutral)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The example-based mapping&apos;s ridge weight (default 0.1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--from is frames, images or all, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Build the active appearance model from the annotated frames and images</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Builds the AAM of §4.1 from every annotated frame and image (or those --from says): shape model, two-segment appearance model (inner mouth and the rest) and the combined model whose parameters c describe each frame, and stores it in the project as its newest model.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Build from annotated video frames, annotated images of the image sets, or both (default all)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the project has no image set; import one with &apos;dvtool images import&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>the project has %n image set(s); say which with --set NAME</source>
        <translation>
            <numerusform>the project has %n image set; say which with --set NAME</numerusform>
            <numerusform>the project has %n image sets; say which with --set NAME</numerusform>
        </translation>
    </message>
    <message>
        <source>the project has no image set &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Imported %n image(s) into the image set &apos;%1&apos;: %2 with landmarks, %3 with a face box</source>
        <translation>
            <numerusform>Imported %n image into the image set &apos;%1&apos;: %2 with landmarks, %3 with a face box</numerusform>
            <numerusform>Imported %n images into the image set &apos;%1&apos;: %2 with landmarks, %3 with a face box</numerusform>
        </translation>
    </message>
    <message>
        <source>No image sets.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1	%n image(s), %2 annotated	%3</source>
        <translation>
            <numerusform>%1	%n image, %2 annotated	%3</numerusform>
            <numerusform>%1	%n images, %2 annotated	%3</numerusform>
        </translation>
    </message>
    <message>
        <source>--format is pts or dlib, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--out FILE.xml is required</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n .pts file(s) of &apos;%1&apos; to %2 (the 34-point lips-and-jaw scheme, not iBUG-68)</source>
        <translation>
            <numerusform>Wrote %n .pts file of &apos;%1&apos; to %2 (the 34-point lips-and-jaw scheme, not iBUG-68)</numerusform>
            <numerusform>Wrote %n .pts files of &apos;%1&apos; to %2 (the 34-point lips-and-jaw scheme, not iBUG-68)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n image(s) of &apos;%1&apos; to %2 (parts 00-33 of the 34-point scheme, not iBUG-68)</source>
        <translation>
            <numerusform>Wrote %n image of &apos;%1&apos; to %2 (parts 00-33 of the 34-point scheme, not iBUG-68)</numerusform>
            <numerusform>Wrote %n images of &apos;%1&apos; to %2 (parts 00-33 of the 34-point scheme, not iBUG-68)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Found a face in %1 of %n image(s) of &apos;%2&apos;</source>
        <translation>
            <numerusform>Found a face in %1 of %n image of &apos;%2&apos;</numerusform>
            <numerusform>Found a face in %1 of %n images of &apos;%2&apos;</numerusform>
        </translation>
    </message>
    <message>
        <source>no face found: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--set NAME is required</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Removed the image set &apos;%1&apos; and its %n annotation(s)</source>
        <translation>
            <numerusform>Removed the image set &apos;%1&apos; and its %n annotation</numerusform>
            <numerusform>Removed the image set &apos;%1&apos; and its %n annotations</numerusform>
        </translation>
    </message>
    <message>
        <source>The image set (not needed when there is one)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import a folder of face photos, or a dlib/imglab XML file, as an image set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adds an image set to the project. A folder: every image in it (.jpg, .png, .ppm, .bmp, .tif, .webp), with the landmarks of the .pts file of the same name when there is one (iBUG-68 files are converted to the 34-point lips-and-jaw scheme; 34-point files are taken as they are). A dlib/imglab XML file: its images with their face boxes and parts (68 parts 00-67 are iBUG-68; 34 parts are the scheme&apos;s own). The images stay where they are; the project refers to them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The set&apos;s name (default: the folder&apos;s or file&apos;s name)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List the image sets, or the images of one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Without --set: one line per image set (name, images, annotated, folder). With --set: one line per image (file, size, where its landmarks came from or &apos;-&apos;, its face box).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List this set&apos;s images</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export an image set&apos;s landmarks as .pts files or dlib XML</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--format pts writes DIR/&lt;image&gt;.pts for every annotated image and copies the images beside them, so DIR is an image set of its own. The points are the 34-point lips-and-jaw scheme: such a file has the layout of an iBUG .pts file but is not iBUG-68. --format dlib writes one dlib/imglab XML file (parts 00-33 of the scheme) whose image paths are relative to it; coordinates are whole numbers, as dlib&apos;s tools require, unless --exact.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The format (default pts)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The folder (pts) or file (dlib) to write (required)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pts: do not copy the images</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dlib: write coordinates with 6 decimals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Find the face box of each image with OpenCV&apos;s face detector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runs OpenCV&apos;s Haar frontal-face cascade (Debian&apos;s package opencv-data) on every image of the set that has no face box yet, and stores the largest face found. The landmarks editor places the mean shape in the lower part of the box. Turned or tilted faces are often missed: draw those boxes by hand.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also images that have a box</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove an image set and its landmarks from the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Removes the set, its images and their annotations from the project (the image files stay).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The set to remove (required)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>textgrid, phn, wrd, lab, mlf, segs, align, or a plugin&apos;s such as eaf (default: by FILE&apos;s extension); Buckeye .phones/.words are read only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Imports one utterance from its files (a video, an optional WAV or FLAC, and label files), or every utterance of FOLDER, matching files by base name: clip.mp4, clip.wav and clip.TextGrid make the utterance &apos;clip&apos;. Label formats: Praat TextGrid, TIMIT .phn/.wrd, HTK .lab/.mlf, Festival .segs, GRID .align, Buckeye .phones/.words, and ELAN .eaf (plugin). A .lab holding only words is taken as the transcript. Problems a reader worked around (an ELAN annotation of no length, left out) are printed as warnings with their file and line. Each utterance is committed on its own: an interrupted import keeps what it finished, and running it again imports the rest.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--head-motion is slight, still, realistic, large or a factor of realistic from 0 to 8, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How the head moves: slightly, a few pixels (default); not at all; as in conversation (sway, roll, leaning in, nods); twice that; or FACTOR times realistic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--format must be csv or pts, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--out FILE.csv is required</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Wrote %n frame(s) of %1 utterance(s), tracked with model %2, to %3</source>
        <translation>
            <numerusform>Wrote %n frame of %1 utterance(s), tracked with model %2, to %3</numerusform>
            <numerusform>Wrote %n frames of %1 utterance(s), tracked with model %2, to %3</numerusform>
        </translation>
    </message>
    <message>
        <source>Export tracked landmarks, flags, residuals and c</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writes the tracks of the newest appearance model, of every tracked utterance or of those given by --utterance. CSV: one row per frame with utterance, frame, time (s), flagged, reinitialised, annotated, residual, the 34 points x0,y0..x33,y33 (image pixels, in the lips-and-jaw scheme&apos;s order: jaw 0-13, outer lip 14-25, inner lip 26-33) and c1..cN; numbers read back exactly. pts: one iBUG-style file per frame, UTTERANCE_FRAME.pts, which &apos;landmarks import&apos; reads back.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file format (default csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The CSV file, or the folder for .pts files (required)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only this utterance (may be repeated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--jaw-rim needs a number such as 0.35, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Band outside the jaw line the appearance covers, as a fraction of each jaw point&apos;s distance from the mouth (0 to 0.5; 0 none; default 0.35 from video frames only, none when images are among the training frames)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>DV Studio: dynamic visemes from speech video, speech animation for any character.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The project (.dvproj) to open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the labelling editor and play the first utterance.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the Animate editor on the first sentence held out of discovery.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the Rig editor on the project&apos;s first rig.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
