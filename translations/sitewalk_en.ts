<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>sitewalk::ai::stages::AnalysisPipeline</name>
    <message>
        <source>The report could not be written: even one frame of hazard %1 does not fit the report model&apos;s context of %2 tokens. Choose a B4 report model with a larger context in the settings (or with --models report=NAME).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The report could not be written: its summary does not fit the report model&apos;s context of %1 tokens. Choose a B4 report model with a larger context in the settings (or with --models report=NAME).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The report model gave no usable finding for hazard %1 (%2). SiteWalk wrote that finding from the frame assessments; check it in the review.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::CameraPanel</name>
    <message>
        <source>Camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No camera frame yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LIVE  frame %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1  severity %2  frame %3  %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1  frame %2  %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>LIVE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last analysed: %1  frame %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last analysed: %1  severity %2  frame %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back to live (Esc)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave review and show the robot&apos;s live camera again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>REVIEW</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::CameraRecorder</name>
    <message>
        <source>Walk-through with %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot create the inspection folder for the walk-through: %1 Choose a folder you can write to, with free space.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The walk-through stopped storing frames: %1 The %2 frame(s) stored so far are kept.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::ExportMenu</name>
    <message>
        <source>Exported to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open an inspection first (File → Open inspection), then export it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An export is already running: wait for it or cancel it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exporting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exporting to %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E&amp;xport</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;PDF report…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;HTML page…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Markdown…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;CSV checklist…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;JSON trace…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;BCF issues for BIM tools…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MC&amp;AP recording for Foxglove…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::ExportRunner</name>
    <message>
        <source>The export was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The folder %1 does not exist and cannot be made here. Choose another folder for the export.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SiteWalk cannot write into the folder %1 (%2). Choose a folder you can write to, such as your Documents folder or a USB drive, and export again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The export could not be written to %1: the disk is full (or the file is too big for it). Free some space or choose another drive, then export again.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::FindingEditor</name>
    <message>
        <source>What you saw on site, who you told, what was agreed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inspector&apos;s notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Confirmed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>False alarm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resolved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 minor ... 5 critical; 4 and 5 are unsafe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Falls</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Housekeeping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PPE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Electrical</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Struck-by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>29 CFR or site policy, e.g. 1926.1053(b)(1), SITE-4(b)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame numbers, e.g. 15, 16</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>YYYY-MM-DD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the changes now (every change is saved and can be undone)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Revert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Title</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Category</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Description</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Citations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corrective action</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Responsible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Due date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a finding to edit it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Added by the inspector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drafted by the model, edited by the inspector (kept on regeneration)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drafted by the model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Give the finding a title.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no frame %1 in this inspection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the due date as YYYY-MM-DD, or leave it empty.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::FindingsPanel</name>
    <message>
        <source>No report yet. Findings appear here when the report is written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n finding(s). Select one to trace it.</source>
        <translation>
            <numerusform>%n finding. Select one to trace it.</numerusform>
            <numerusform>%n findings. Select one to trace it.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1  %2  (severity %3, %n frame(s))</source>
        <translation>
            <numerusform>%1  %2  (severity %3, %n frame)</numerusform>
            <numerusform>%1  %2  (severity %3, %n frames)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::Fn</name>
    <message>
        <source>Saved.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::HazardBox</name>
    <message>
        <source>Hazard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, held for review</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::InspectionReader</name>
    <message>
        <source>This folder is not a SiteWalk inspection (no inspection.sqlite). Choose the folder an inspection was saved in.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not open the inspection: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No inspection is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not read the inspection: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not trace the frame: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not trace the finding: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::MainWindow</name>
    <message>
        <source>Floor plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n model(s)</source>
        <translation>
            <numerusform>%n model</numerusform>
            <numerusform>%n models</numerusform>
        </translation>
    </message>
    <message>
        <source>not reachable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>checking…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SiteWalk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SiteWalk – %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3D map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verdict timeline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mission</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Safety</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Mission</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STOP (Space)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop: the robot stops and its motors go soft. Key: Space</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New inspection…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open inspection…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import video…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export report…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Daylight theme</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Large controls</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset layout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Full screen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stand &amp;up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Lie down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Keyboard teleop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive with W/A/S/D and Q/E while holding Shift (dead-man key)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Run route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pause route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Stop route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Diagnostics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About SiteWalk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No translation for language &quot;%1&quot;; keeping the current one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open an inspection folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import a video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Videos (*.mp4 *.mov *.avi *.mkv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keyboard teleop on: hold Shift and use W/A/S/D, Q/E.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keyboard teleop off.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About SiteWalk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;SiteWalk %1&lt;/h3&gt;&lt;p&gt;Construction-site safety inspection with a Unitree Go2: map, camera, per-frame verdicts and a traceable report.&lt;/p&gt;&lt;p&gt;Build %2&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal noted. Connect a robot to drive there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Opened %1: %n frame(s)</source>
        <translation>
            <numerusform>Opened %1: %n frame</numerusform>
            <numerusform>Opened %1: %n frames</numerusform>
        </translation>
    </message>
    <message>
        <source>Choose the folder of the inspection to open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No robot link is built into this program.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connected to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not connect to the robot: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not connect to the robot.

%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot alarm: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop: the robot is stopped and its motors are soft.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop could not be confirmed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop: no robot is connected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP sent.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Diagnostics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The report can be read but not edited: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Walk-through with the laptop camera…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the video file to import.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;table&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Space&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Emergency stop (always)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+T&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Keyboard teleop on/off; then hold &lt;b&gt;Shift&lt;/b&gt; with W/S, A/D, Q/E&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Up / Ctrl+Down&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Stand up / lie down&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+K / Ctrl+Shift+K&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Connect / disconnect the robot&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+N / Ctrl+O&lt;/b&gt;&lt;/td&gt;&lt;td&gt;New / open inspection&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;F5 / F6 / Shift+F5&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Run / pause / stop the route&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+R&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Record a route while driving by teleop / stop recording&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;N, G, W&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Map: navigate, set goal, edit waypoints&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;T, F, R&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Map: top-down, follow robot, reset view&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Home&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Map: find the robot and follow it again&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Esc&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Leave review: back to the live camera&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+1 / Ctrl+2&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Drive layout / Review layout&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Arrows, +, −&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Map: orbit (Shift: pan), zoom; timeline: previous/next frame, zoom&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Shift+D / Ctrl+Shift+L&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Daylight theme / large controls&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Tab&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Move between panels&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated Go2 (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Webhook…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Send this inspection&apos;s events (report ready, a finding&apos;s status changed) to a site office&apos;s system</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open an inspection first: a webhook belongs to one inspection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The webhook cannot be set: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Webhook saved. Events are sent while this inspection is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GUI event loop: worst stall %1 ms (%2 ms of it the console&apos;s own work), mean lateness %3 ms over %4 samples; pauses of the whole computer: %5 (longest %6 ms).
Robot link: %7
Ollama: %8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Drive layout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera and map large, for driving the robot (Ctrl+1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;view layout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report and trace large, for reviewing the findings (Ctrl+2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Back to live camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave review and show the live camera (Esc)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Showing the live camera.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::MapView</name>
    <message>
        <source>&amp;Navigate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Orbit, pan and zoom the view (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Goal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click the floor to send the robot there; drag to set its heading (G)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Waypoints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click to add a waypoint, drag one to move it, Delete removes it (W)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Top-down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Look straight down on the map (T)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Follow robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the robot in the centre of the view (F)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the whole map (R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Delete waypoint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save route…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Load route…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag to orbit, right-drag or Shift+drag to pan, wheel to zoom; arrow keys work too</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal set at (%1, %2) m, heading %3°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SiteWalk routes (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Route saved to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load route</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Loaded %n waypoint(s)</source>
        <translation>
            <numerusform>Loaded %n waypoint</numerusform>
            <numerusform>Loaded %n waypoints</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Voxels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the OctoMap voxels on or off (V)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Showing %1 of %2 voxels (thinned evenly to keep the view fast).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Voxels made from the point map (%1 m cubes): no saved OctoMap here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Navigate</source>
        <comment>map tool</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal</source>
        <comment>map tool</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Waypoints</source>
        <comment>map tool</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Top-down</source>
        <comment>map tool</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Follow</source>
        <comment>map tool</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset</source>
        <comment>map tool: reset the view</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Voxels</source>
        <comment>map tool</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete waypoint</source>
        <comment>map tool</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save route</source>
        <comment>map tool</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load route</source>
        <comment>map tool</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Find &amp;robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Centre the view on the robot and follow it again (Home)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Find robot</source>
        <comment>map tool</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No robot position yet: connect a robot or open an inspection with poses.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::MediaSources</name>
    <message numerus="yes">
        <source>Importing %1: %n frame(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Walk-through started: frames are stored in %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Walk-through: %n frame(s) stored</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Walk-through ended: %n frame(s) stored.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>SiteWalk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Another import or walk-through is running: stop it first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Importing %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Imported %n frame(s) from the video.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Walk-through: starting the camera…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::MissionControl</name>
    <message>
        <source>The report is written: its findings are in the Report panel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The scene&apos;s inspection route is loaded (%n waypoint(s)); press Run route (F5).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Connect a robot first (Robot ▸ Connect), then run the route.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The route has no waypoints: add some on the map with the Waypoints tool (W).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot is not standing (emergency stop or lying down): stand it up (Ctrl+Up), then run the route again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot is not standing: stand it up (Ctrl+Up) before sending it to a goal.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analysing the waiting frames again…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Going to the goal.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Route started.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>On the way to the goal.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>On the way to waypoint %1 of %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reached waypoint %1 of %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The way to waypoint %1 is blocked; trying to get free (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Localization lost: the robot stopped and waits for SLAM to find its place.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Localization is back; the route goes on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Route paused. Resume (F6) goes on from here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Route resumed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Route completed %n time(s); walking it again.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Goal reached.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Route complete: every waypoint reached.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The mission failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Route stopped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Resume route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pause route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Retry &amp;analysis of waiting frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A route is being recorded: stop the recording (Ctrl+R) before running it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording waits for SLAM to place the robot on the map; keep it still a moment.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Recording the route: %n waypoint(s) so far. Press Stop recording (Ctrl+R) when done.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Connect a robot first (Robot ▸ Connect), then record the route while you drive it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A route is running: stop it (Shift+F5) before recording a new one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Recording makes a new route. Replace the %n waypoint(s) of the current route? (Save it first with Save route… to keep it.)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Record a new route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording the route: drive the robot with keyboard teleop (Ctrl+T, then hold Shift with W/A/S/D, Q/E). A waypoint is added every %1 m and at each turn. Press Stop recording (Ctrl+R) when done.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording stopped: no waypoint was recorded (the robot&apos;s position was not known yet).</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Route recorded: %n waypoint(s). Move them on the map or edit the table, save the route (Save route…) or run it (F5).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Stop rec&amp;ording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rec&amp;ord route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive the robot by keyboard teleop (Ctrl+T) and a waypoint is recorded every few metres; press again to stop. Key: Ctrl+R</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preparing hybrid retrieval: the regulations are embedded with %1, once (later analyses reuse them); the frames wait meanwhile.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Embedding regulations…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Embedding regulations %v/%m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hybrid retrieval is ready: the regulations were embedded in %1 s.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::MissionPanel</name>
    <message>
        <source>x (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>heading (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Run route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;top route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Res&amp;ume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;peat the route until stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Walk the route again and again (a patrol) until you stop it</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Retry analysis (%n frame(s))</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Send the frames that wait or failed to the AI stages again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record route</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive the robot with keyboard teleop (Ctrl+T) and a waypoint is added every few metres and at each turn; press again to stop. Shortcut: Ctrl+R</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a waypoint every</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m</source>
        <comment>metres</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distance the robot walks between two recorded waypoints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add waypoints on the map (Waypoints tool) or record them while driving (Record route), then run the route.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::OllamaProbe</name>
    <message>
        <source>The server&apos;s model list is far too large: is it Ollama?</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::ReviewPanel</name>
    <message>
        <source>Exported to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add from frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a finding of your own from the frame chosen below</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Merge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Merge the selected findings into the first one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Split</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Split the selected finding into one finding per frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF report...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HTML page...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Markdown...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV checklist...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>JSON trace...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>BCF issues for BIM tools...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MCAP recording for Foxglove...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Entry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Category</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Title</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame verdict</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>really safe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>really unsafe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Why (kept beside the model&apos;s verdict)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Override</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open an inspection to review its findings.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every change is saved at once. Reviewing as %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The inspector&apos;s: kept when the report is regenerated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model&apos;s draft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>model: %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>model: not assessed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New finding</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only a finding with two or more frames can be split.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export the inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exporting to %1...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF report (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HTML page (*.html)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Markdown (*.md)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>JSON trace (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV checklist (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>BCF issues for BIM tools (*.bcfzip)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MCAP recording for Foxglove (*.mcap)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::RobotPanel</name>
    <message>
        <source>Link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Battery</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Latency</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stand &amp;up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Lie down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed limit: %1 m/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Keyboard teleop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Off. Turn on to drive with the keyboard.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moving: release Shift to stop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold Shift (dead-man) with W/S forward/back, A/D sideways, Q/E turn.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>idle</source>
        <comment>robot mode</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>balance stand</source>
        <comment>robot mode</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>walking</source>
        <comment>robot mode</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lying down</source>
        <comment>robot mode</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>damped (emergency stop)</source>
        <comment>robot mode</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recovery stand</source>
        <comment>robot mode</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>disconnected</source>
        <comment>robot link</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting</source>
        <comment>robot link</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ok</source>
        <comment>robot link</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>degraded</source>
        <comment>robot link</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lost</source>
        <comment>robot link</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 % (%2 V)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::SavedMap</name>
    <message>
        <source>The saved map %1 cannot be read (%2); the findings are shown without it.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::SettingsDialog</name>
    <message>
        <source>How long any later request may wait for its first words before it is tried again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How long a model&apos;s first request may wait for its first words while the server loads the model (a large model on a laptop GPU can take minutes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wait for an &amp;answer to start:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wait for a mo&amp;del to load:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The system&apos;s (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ask the server which models are installed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ollama &amp;endpoint:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>B1 &amp;caption model:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>B2 &amp;rules model:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>B3 &amp;assessment model:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>B4 re&amp;port model:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analysis &amp;frame rate (per s):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Falls</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Housekeeping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PPE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Electrical</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Struck-by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsafe from severity (%1):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;trieval:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>T&amp;heme:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keywords (BM25)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hybrid (keywords + embeddings)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Daylight (high contrast)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Large touch-friendly controls</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames of this category at or above this severity count as unsafe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No installed models found: is Ollama running at this address?</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n model(s) installed on the server.</source>
        <translation>
            <numerusform>%n model installed on the server.</numerusform>
            <numerusform>%n models installed on the server.</numerusform>
        </translation>
    </message>
    <message>
        <source>E&amp;mbedding model:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model hybrid retrieval embeds the regulations and each caption with (install it with ollama pull)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is another machine reached over plain HTTP: camera frames and site descriptions will leave this machine unencrypted. Use http://127.0.0.1:11434 or an HTTPS endpoint you trust.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::StartDialog</name>
    <message>
        <source>Start an inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where do you want to inspect?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Simulated site (no robot needed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unitree &amp;Go2 on the network</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a &amp;past inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import a &amp;video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Camera on this computer (walk-through on foot)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Camera on this computer (none found)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sc&amp;ene:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Network &amp;interface:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DDS &amp;domain id:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;LiDAR topic:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inspection &amp;folder:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Video &amp;file:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open an inspection folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import a video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Videos (*.mp4 *.mov *.avi *.mkv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames from the default camera are stored at the analysis frame rate as you walk, and analysed like the robot&apos;s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No camera found: plug one in or choose another source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scene A: ladder beside a forklift, bricks, no PPE, cords in water</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scene B: ladder on a machine, no hard hat, bricks, raised load, cords in water</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scene C: work atop a machine, person on a lift table, raised load, cords in water</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corridor (University of Freiburg building 079): out and back, closing a loop</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::StatusIndicators</name>
    <message>
        <source>Robot: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Battery: –</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Battery: %1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Localization: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>–</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ollama: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not checked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analysis %v/%m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unencrypted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Webhook: %1 sent, %2 waiting</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::ToolbarLabels</name>
    <message>
        <source>New</source>
        <comment>toolbar: new inspection</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open</source>
        <comment>toolbar: open inspection</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Video</source>
        <comment>toolbar: import a video</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera</source>
        <comment>toolbar: walk-through with the laptop camera</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run</source>
        <comment>toolbar: run the route</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <comment>toolbar: pause the route</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End route</source>
        <comment>toolbar: stop the route (not the emergency stop)</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stand</source>
        <comment>toolbar: stand up</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lie down</source>
        <comment>toolbar: lie down</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Teleop</source>
        <comment>toolbar: keyboard teleoperation</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Daylight</source>
        <comment>toolbar: daylight theme</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive</source>
        <comment>toolbar: the Drive layout (camera and map large)</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Review</source>
        <comment>toolbar: the Review layout (report and trace large)</comment>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::TracePanel</name>
    <message>
        <source>Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What it says</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a report line, a finding or a frame to see where it came from.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no pose recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>map position (%1, %2) m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame %1 at %2 s, %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Override</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 by %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;A person set this frame to &lt;b&gt;%1&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;%2&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, severity %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;%1 Safety assessment&lt;/h3&gt;&lt;p&gt;&lt;b&gt;%2&lt;/b&gt;, severity %3 of 5&lt;/p&gt;&lt;p&gt;%4&lt;/p&gt;&lt;p&gt;&lt;i&gt;Rule cited:&lt;/i&gt; %5&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n rule(s)</source>
        <translation>
            <numerusform>%n rule</numerusform>
            <numerusform>%n rules</numerusform>
        </translation>
    </message>
    <message>
        <source>&lt;h3&gt;%1 Regulation rules&lt;/h3&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;%1 (%2)&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Principle:&lt;/b&gt; %3&lt;/p&gt;&lt;p&gt;&lt;b&gt;Check:&lt;/b&gt; %4&lt;/p&gt;&lt;p&gt;&lt;b&gt;Cites:&lt;/b&gt; %5&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Flags:&lt;/b&gt; %1&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clauses</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n clause(s) retrieved (%1)</source>
        <translation>
            <numerusform>%n clause retrieved (%1)</numerusform>
            <numerusform>%n clauses retrieved (%1)</numerusform>
        </translation>
    </message>
    <message>
        <source>&lt;h3&gt;Retrieved clauses&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Query:&lt;/b&gt; %1&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>score %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;%1 Scene description&lt;/h3&gt;&lt;p&gt;%2&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;Frame %1, %2 × %3 px&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;%1 %2&lt;/h3&gt;&lt;p&gt;%3&lt;/p&gt;&lt;p&gt;&lt;b&gt;Severity&lt;/b&gt; %4, &lt;b&gt;category&lt;/b&gt; %5, &lt;b&gt;status&lt;/b&gt; %6&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Corrective action:&lt;/b&gt; %1&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skipped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;Not analysed&lt;/h3&gt;&lt;p&gt;%1&lt;/p&gt;&lt;p&gt;&lt;i&gt;Frame selection:&lt;/i&gt; %2&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::Verdict</name>
    <message>
        <source>pending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>safe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unsafe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>skipped</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::VerdictTimeline</name>
    <message>
        <source>Verdict timeline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No frames yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame %1 at %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (severity %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, set by a person</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::VideoImportJob</name>
    <message>
        <source>The video file %1 was not found. Check that the drive is plugged in and choose the file again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SiteWalk cannot read %1 as a video: it is not a format it can decode (MP4/H.264, AVI/MJPG, MKV, MOV) or the file is damaged. Copy it again from the camera, or re-encode it (for example: ffmpeg -i input -c:v libx264 output.mp4) and import the new file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot create the inspection folder: %1 Choose a folder you can write to, with free space.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No frame of %1 could be stored: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Import cancelled: the %n frame(s) decoded so far are kept.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 ends early or is damaged after %2 s: the %n frame(s) up to there were imported and kept, and the analysis can run on them. To get the rest, copy the video again from the camera and import it once more.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::VoxelLayer</name>
    <message>
        <source>The OctoMap file %1 cannot be read.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is not an OctoMap binary file (.bt) or is damaged; the voxels are drawn from the point map instead.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::VtkSceneRenderer</name>
    <message>
        <source>The 3D view needs an X display (run under a desktop session or xvfb-run).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>VTK could not create an OpenGL window.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::VtkView</name>
    <message>
        <source>Preparing the 3D view…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::WalkThrough</name>
    <message>
        <source>No camera found: plug one in or choose another source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The camera stopped: %1. Check its cable, then start the walk-through again.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::WaypointList</name>
    <message>
        <source>The waypoint file is not valid JSON (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This is not a SiteWalk waypoint file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A waypoint in the file has no x or y.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::WebhookDialog</name>
    <message>
        <source>Webhook</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SiteWalk can tell a site office&apos;s system when this inspection&apos;s report is ready and when a finding&apos;s status changes: it sends a JSON event to the address below, signed with the secret you share with that system. Events wait while it is unreachable.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>https://example.com/sitewalk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave empty to keep the current secret</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At least %1 characters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From file…</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Also send the %n event(s) recorded while no webhook was set</source>
        <translation>
            <numerusform>Also send the event recorded while no webhook was set</numerusform>
            <numerusform>Also send the %n events recorded while no webhook was set</numerusform>
        </translation>
    </message>
    <message>
        <source>Allow plain http:// to another machine (events travel unencrypted)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Address:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Secret:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove webhook</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file that holds the webhook secret</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::runtime::AiWorker</name>
    <message>
        <source>%1 down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 busy %2 of %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model servers: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The SLAM map could not be recorded with the inspection: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The inspection could not be created in %1: %2. Frames are not being recorded; check the folder in the settings or free some disk space.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A frame could not be saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The analysis cannot start: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hybrid retrieval is not available (%1), so regulations are found by keywords only; the analysis goes on. To use it, pull the embedding model with `ollama pull %2` and check that Ollama is running, or choose Keywords in Settings.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame %1 could not be analysed: %2. It is marked failed; Mission ▸ Retry analysis tries again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no answer</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The analysis stopped: %1 %n frame(s) wait for analysis; they are kept and analysed when you retry (Mission ▸ Retry analysis) or when Ollama answers again.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sitewalk::runtime::AutonomyWorker</name>
    <message>
        <source>There is no map to save yet: SLAM has not had a LiDAR sweep.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>relocalized</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>starting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tracking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>degraded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1 (%n sweep(s) dropped)</source>
        <translation>
            <numerusform>%1 (%n sweep dropped)</numerusform>
            <numerusform>%1 (%n sweeps dropped)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sitewalk::runtime::LiveRuntime</name>
    <message>
        <source>The SLAM map was not saved with the inspection: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::runtime::RobotWorker</name>
    <message>
        <source>No robot is configured.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not create the robot link: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This robot link is not available in this build.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No robot is connected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stand up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lie down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Balance stand</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::runtime::Verdict</name>
    <message>
        <source>Not analysed: nearly the same image and place as the frame before it.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::runtime::Webhook</name>
    <message>
        <source>&apos;%1&apos; is not a webhook address; give one like https://example.com/sitewalk or http://127.0.0.1:8080/hook.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The webhook address %1 holds a user name or password; leave them out: the events are signed with the secret instead.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The webhook %1 is another machine reached over plain HTTP: the events would leave this machine unencrypted. Use an https:// address, or http://127.0.0.1 for a receiver on this machine.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The webhook secret is too short (%1 characters): give one of at least %2, for example the output of &apos;openssl rand -hex 32&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot keep the webhook secret in %1: %2. Check that the folder can be written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Webhook: none set (%n event(s) kept, not sent)</source>
        <translation>
            <numerusform>Webhook: none set (%n event kept, not sent)</numerusform>
            <numerusform>Webhook: none set (%n events kept, not sent)</numerusform>
        </translation>
    </message>
    <message>
        <source>Webhook: none set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Webhook: %1 sent, %2 waiting</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>, %n refused by the receiver</source>
        <translation>
            <numerusform>, %n refused by the receiver</numerusform>
            <numerusform>, %n refused by the receiver</numerusform>
        </translation>
    </message>
    <message>
        <source> (next try in %1 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last problem: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no answer within %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Webhook events cannot be sent: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SiteWalk stopped before the webhook answered</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the webhook answered with a redirect (HTTP %1 to %2), which SiteWalk does not follow: set the webhook to the address the events should go to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nowhere</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the webhook refused the event: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the webhook answered %1; trying again later</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1; trying again later</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the webhook could not be reached (%1); trying again later</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no answer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This computer has no secret for the webhook of this inspection (the folder was copied or the secret removed), so nothing is sent: set the webhook again on this computer (sitewalk-cli webhook set, or Edit ▸ Webhook in the console).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::FloorPlanView</name>
    <message>
        <source>map +y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open an inspection to see its floor plan.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No frame of this inspection has a position, so there is no plan to draw.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N</source>
        <comment>north arrow</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Legend</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planned path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Path walked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Waiting for the map: it is drawn here as the robot walks.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>HazardIcon</name>
    <message>
        <source>Hazard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Falls</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Housekeeping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protective equipment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Electrical</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Struck by objects</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Other hazard</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>HazardState</name>
    <message>
        <source>New</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seen again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not seen where it was</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not covered this visit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resolved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>False alarm</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
