<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>CellForms</name>
    <message>
        <source>Choose the %1 CAD file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 file %2 is not in the document; choose it again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CAD units</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The length unit the CAD file is drawn in.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The box the parts lie in: its inner size and where the centre of its inner floor is in the cell.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pose of the inner floor centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inner size (length, width, height)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wall thickness</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Floor thickness</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End-effector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The tool on the robot&apos;s flange: its kind, its CAD model (flange frame) and the tool centre point (TCP), whose +Z points out of the tool.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CAD model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STL, OBJ, DAE or PLY file in the flange frame.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TCP in the flange frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cup or magnet radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jaw stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finger thickness</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tool</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The 3D sensor: its pinhole intrinsics in pixels and its pose in the cell (+Z is the viewing direction).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Focal length x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Focal length y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Principal point x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Principal point y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Intrinsics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pose in the cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Projector baseline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the camera&apos;s image size and focal lengths.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Part</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The part to pick: its CAD model, the unit it is drawn in and its mass.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STL, OBJ, DAE or PLY file of the part.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>part</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Size: %1 x %2 x %3 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — very small: is the CAD drawn in another unit?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — very large: is the CAD drawn in another unit?</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pose in the cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mounting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Base pose in the cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Base link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flange link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grasps tried per cycle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Failed cycles before a fault</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning time per motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clearance above the bin rim</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Random seed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture the next frame during the drop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture and localize while the robot is out of the camera&apos;s view (from the step marked view_clear): perception hides behind motion.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shake the bin when nothing can be picked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A vibrator on a robot controller output shakes the pile when parts are found but none has a grasp left, or parts lie in the bin that the localizer does not find.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vibrator output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot controller output wired to the vibrator.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shake duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shakes without a pick before the run ends</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When parts lie in the bin but none is found</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Such cycles in a row before the run stops</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raised area that means the bin is not empty</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Builds a bin-picking cell and writes its pipeline archive.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pipeline archive (.pdk) to open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write a PNG of every step into DIR and quit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load plugins from DIR as well.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::gui::FieldEditor</name>
    <message>
        <source>Choose a file or folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>roll</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pitch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yaw</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>values separated by commas</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>JSON list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot be read as a list: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::gui::LogView</name>
    <message>
        <source>Filter text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Level:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Debug</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Info</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::gui::SchemaForm</name>
    <message>
        <source>Show advanced parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This implementation has no parameters.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::monitor</name>
    <message>
        <source>Emergency stop: the robot and the tool are halted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The gripper did not get the part or lost it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A device reported a fault</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A device does not answer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot cannot reach the parts that are left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The cell stopped on a fault</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset and retry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skip the part and go on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop the run</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::monitor::CycleChart</name>
    <message>
        <source>Cycle time per cycle (cell clock, s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no cycle yet</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::monitor::DevicePanel</name>
    <message>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gripper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3D camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>2D camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Devices&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not connected</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::monitor::EventLogPanel</name>
    <message>
        <source>All events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faults and warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cycles and states</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grasps and motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames and poses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Engine log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter text</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::monitor::FrameImagePanel</name>
    <message>
        <source>no frame yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1, %2 x %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::monitor::MonitorWindow</name>
    <message>
        <source>Run ended: %1 (%2 picks, %3 failed cycles)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready: press Start to run the cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pipeline could not be loaded: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PickingDK Monitor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Event log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour the cloud by intensity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open &apos;%1&apos;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PickingDK Monitor - %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loading the pipeline ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cycle %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 picks, %2 failed, %3 faults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>REC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The cell is faulted: check it, then press Reset before starting again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The cell is faulted: check it, then press Reset before a step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopping after this cycle ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fault reset: the cell is ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recording is incomplete: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording saved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record into folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot record: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording frames and events into %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dismiss</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The cell is still ending its cycle; try again in a moment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pipeline script ended</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pipeline script stopped (exit code %1): see the Script tab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; was not opened: its pipeline script was not trusted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PickingDK Monitor - pipeline script of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Running the pipeline script of &apos;%1&apos; (its own process; the 3D view does not follow it)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::monitor::ParamsEditor</name>
    <message>
        <source>Parameters as JSON; checked against the implementation&apos;s schema on Run</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::monitor::ReplayPanel</name>
    <message>
        <source>Open recording...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt; Previous</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next &gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Localization</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grasping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run on this frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a recording folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1: %2 part(s) localized in %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; grasping failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; %1 grasp(s) in %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the recording: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2 frames)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read frame %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1 of %2: %3 points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a recording first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fix the parameters first:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>running %1 on frame %2 ...</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::monitor::ScriptProcess</name>
    <message>
        <source>a pipeline script is running already</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot start &apos;%1&apos; for the pipeline script: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::monitor::ScriptTrustDialog</name>
    <message>
        <source>Run the archive&apos;s pipeline script?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; holds a pipeline script, &lt;tt&gt;pipeline.py&lt;/tt&gt;. It runs with your rights, like any program: trust it only when you have read it and know where the archive comes from. A changed script has another SHA-256 and is asked about again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SHA-256 of pipeline.py:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trust and run</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::monitor::StatisticsPanel</name>
    <message>
        <source>Cycle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cycle s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Localize s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grasp s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motion s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Poses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 cycles, %2 picks, %3 failed, %4 faults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> | %1 s per pick, %2 picks/h</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> | compute %1 s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::wizard::DeviceTestPanel</name>
    <message>
        <source>Test connection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connects to the device with the parameters above, reads its state and disconnects again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not connected: the device did not answer within %1 s. Check that it is on and wired and its address above, then test again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting to %1 at %2 ...</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::wizard::EnvironmentPage</name>
    <message>
        <source>Add CAD model…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Environment models (optional):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Environment CAD model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Environment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add the fixed surroundings of the robot (STL, OBJ, DAE or PLY): tables, fences, conveyors. The planner avoids them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add an environment model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove an environment model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Place an environment model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The environment model %1 is missing; add it again.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::wizard::GraspPage</name>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>approach x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>approach y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>approach z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>distance (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tilt tol. (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rotation tol. (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>priority</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove grasp point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n-fold rotational symmetry about the part&apos;s z axis (1: none).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Body of revolution about z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Symmetry order about z:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grasp points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a grasp point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove a grasp point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row %1: &apos;%2&apos; is not a number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit a grasp point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit the part&apos;s symmetry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add at least one grasp point: click on the part in the 3D view.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click on the part&apos;s surface to add a grasp point there; the tool approaches against the surface normal and is drawn where it would hold the part. Edit the values in the table.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::wizard::PosesPage</name>
    <message>
        <source>Home pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drop pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy home to drop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy the home pose to the drop pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Home and drop poses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a robot first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog the home pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog the drop pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TCP: x %1 mm, y %2 mm, z %3 mm; roll %4°, pitch %5°, yaw %6°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a robot first (previous step).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 has %2 joint values, the robot has %3 joints.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>home pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>drop pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog the joints, or drag the TCP sphere in the 3D view, to the home pose (clear of the bin and the camera&apos;s view) and to the pose where the part is dropped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot cannot reach the TCP at x %1 mm, y %2 mm, z %3 mm with this orientation (%4). The joints stay as they were.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag the home pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag the drop pose</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::wizard::ReachPanel</name>
    <message>
        <source>Check reach</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tries a top-down pick at 100 points over the bin floor (inverse kinematics and collisions) and draws them: green reachable, red not.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the robot first (next page), then come back to check the reach.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The reach cannot be checked: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All %1 pick positions over the bin floor are reachable from above.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 pick positions reachable from above; the red ones are not (first: %3). Move the bin or the robot.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::wizard::RobotPage</name>
    <message>
        <source>(no robot)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load URDF from disk…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot model:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot description</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>URDF (*.urdf *.xml)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a bundled robot or load a URDF, then place its base in the cell.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This URDF cannot be used: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Place the robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No robot chosen yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 moving joints, chain %3 → %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot does not load: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a robot model.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::wizard::SectionPage</name>
    <message>
        <source>Edit %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::wizard::ServicesPage</name>
    <message>
        <source>2D capture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3D capture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Localization</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grasping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Path planning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot control</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gripper control</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Services</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose who serves each step of the cycle: a real device or algorithm, or a virtual one that simulates it. The parameters below come from the plugin.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (not installed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not used.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This plugin is not loaded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the %1 plugin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit the %1 parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a plugin for %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the plugin %2 is not installed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(choose a plugin)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::wizard::StepsPage</name>
    <message>
        <source>Pipeline name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tool</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standard cycle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cycle settings:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename the pipeline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove a step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit the cycle settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The motions of one picking cycle, in order: where the robot goes, how it moves and what the tool does there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit the action steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reorder the steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the standard cycle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recovery:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit the recovery settings</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::wizard::ToolPage</name>
    <message>
        <source>CAD model from disk (enter the TCP below)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bundled tool:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no bundled tool &apos;%1&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The bundled tool &apos;%1&apos; is not a valid tool: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the bundled tool %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>pdk::wizard::WizardWindow</name>
    <message>
        <source>&lt; Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next &gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1. Scene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>2. Grasp points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3. Plugins</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open archive…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save &amp;as…</source>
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
        <source>Reset the 3D camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Please fix this before going on:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1[*] — PickingDK wizard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PickingDK wizard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The archive %1 cannot be opened: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The archive was not saved, nothing is lost: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the pipeline archive</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pipeline archives (*.pdk)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a pipeline archive</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The cell has changes that are not saved. Save them first?</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Saved %1, but a run would stop on %n problem(s); fix and save again:
• %2</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
</TS>
