<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de" sourcelanguage="en">
<context>
    <name>CellForms</name>
    <message>
        <source>Choose the %1 CAD file.</source>
        <translation>Wählen Sie die CAD-Datei für %1.</translation>
    </message>
    <message>
        <source>The %1 file %2 is not in the document; choose it again.</source>
        <translation>Die Datei %2 für %1 fehlt im Dokument; wählen Sie sie erneut.</translation>
    </message>
    <message>
        <source>CAD units</source>
        <translation>CAD-Einheit</translation>
    </message>
    <message>
        <source>The length unit the CAD file is drawn in.</source>
        <translation>Die Längeneinheit, in der die CAD-Datei gezeichnet ist.</translation>
    </message>
    <message>
        <source>Bin</source>
        <translation>Behälter</translation>
    </message>
    <message>
        <source>The box the parts lie in: its inner size and where the centre of its inner floor is in the cell.</source>
        <translation>Die Kiste, in der die Teile liegen: ihre Innenmaße und wo die Mitte ihres inneren Bodens in der Zelle liegt.</translation>
    </message>
    <message>
        <source>Pose of the inner floor centre</source>
        <translation>Pose der Bodenmitte (innen)</translation>
    </message>
    <message>
        <source>Inner size (length, width, height)</source>
        <translation>Innenmaße (Länge, Breite, Höhe)</translation>
    </message>
    <message>
        <source>Wall thickness</source>
        <translation>Wandstärke</translation>
    </message>
    <message>
        <source>Floor thickness</source>
        <translation>Bodenstärke</translation>
    </message>
    <message>
        <source>End-effector</source>
        <translation>Endeffektor</translation>
    </message>
    <message>
        <source>The tool on the robot&apos;s flange: its kind, its CAD model (flange frame) and the tool centre point (TCP), whose +Z points out of the tool.</source>
        <translation>Das Werkzeug am Roboterflansch: seine Art, sein CAD-Modell (im Flanschkoordinatensystem) und der Werkzeugmittelpunkt (TCP), dessen +Z aus dem Werkzeug heraus zeigt.</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>CAD model</source>
        <translation>CAD-Modell</translation>
    </message>
    <message>
        <source>STL, OBJ, DAE or PLY file in the flange frame.</source>
        <translation>STL-, OBJ-, DAE- oder PLY-Datei im Flanschkoordinatensystem.</translation>
    </message>
    <message>
        <source>TCP in the flange frame</source>
        <translation>TCP im Flanschkoordinatensystem</translation>
    </message>
    <message>
        <source>Cup or magnet radius</source>
        <translation>Radius von Sauger oder Magnet</translation>
    </message>
    <message>
        <source>Jaw stroke</source>
        <translation>Backenhub</translation>
    </message>
    <message>
        <source>Finger thickness</source>
        <translation>Fingerstärke</translation>
    </message>
    <message>
        <source>tool</source>
        <translation>das Werkzeug</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>The 3D sensor: its pinhole intrinsics in pixels and its pose in the cell (+Z is the viewing direction).</source>
        <translation>Der 3D-Sensor: seine intrinsischen Lochkamera-Parameter in Pixeln und seine Pose in der Zelle (+Z ist die Blickrichtung).</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Breite</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>Focal length x</source>
        <translation>Brennweite x</translation>
    </message>
    <message>
        <source>Focal length y</source>
        <translation>Brennweite y</translation>
    </message>
    <message>
        <source>Principal point x</source>
        <translation>Hauptpunkt x</translation>
    </message>
    <message>
        <source>Principal point y</source>
        <translation>Hauptpunkt y</translation>
    </message>
    <message>
        <source>Intrinsics</source>
        <translation>Intrinsische Parameter</translation>
    </message>
    <message>
        <source>Pose in the cell</source>
        <translation>Pose in der Zelle</translation>
    </message>
    <message>
        <source>Projector baseline</source>
        <translation>Projektorbasis</translation>
    </message>
    <message>
        <source>Enter the camera&apos;s image size and focal lengths.</source>
        <translation>Geben Sie Bildgröße und Brennweiten der Kamera ein.</translation>
    </message>
    <message>
        <source>Part</source>
        <translation>Teil</translation>
    </message>
    <message>
        <source>The part to pick: its CAD model, the unit it is drawn in and its mass.</source>
        <translation>Das zu greifende Teil: sein CAD-Modell, die Einheit, in der es gezeichnet ist, und seine Masse.</translation>
    </message>
    <message>
        <source>STL, OBJ, DAE or PLY file of the part.</source>
        <translation>STL-, OBJ-, DAE- oder PLY-Datei des Teils.</translation>
    </message>
    <message>
        <source>Mass</source>
        <translation>Masse</translation>
    </message>
    <message>
        <source>part</source>
        <translation>das Teil</translation>
    </message>
    <message>
        <source>Size: %1 x %2 x %3 mm</source>
        <translation>Größe: %1 x %2 x %3 mm</translation>
    </message>
    <message>
        <source> — very small: is the CAD drawn in another unit?</source>
        <translation> — sehr klein: ist das CAD in einer anderen Einheit gezeichnet?</translation>
    </message>
    <message>
        <source> — very large: is the CAD drawn in another unit?</source>
        <translation> — sehr groß: ist das CAD in einer anderen Einheit gezeichnet?</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Pose in the cell</source>
        <translation>Pose in der Zelle</translation>
    </message>
    <message>
        <source>Mounting</source>
        <translation>Montage</translation>
    </message>
    <message>
        <source>Base pose in the cell</source>
        <translation>Basispose in der Zelle</translation>
    </message>
    <message>
        <source>Base link</source>
        <translation>Basisglied</translation>
    </message>
    <message>
        <source>Flange link</source>
        <translation>Flanschglied</translation>
    </message>
    <message>
        <source>Grasps tried per cycle</source>
        <translation>Greifversuche pro Zyklus</translation>
    </message>
    <message>
        <source>Failed cycles before a fault</source>
        <translation>Fehlgeschlagene Zyklen bis zur Störung</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>Planning time per motion</source>
        <translation>Planungszeit pro Bewegung</translation>
    </message>
    <message>
        <source>Clearance above the bin rim</source>
        <translation>Abstand über dem Behälterrand</translation>
    </message>
    <message>
        <source>Random seed</source>
        <translation>Zufallsstartwert</translation>
    </message>
    <message>
        <source>Capture the next frame during the drop</source>
        <translation>Nächstes Bild während der Ablage aufnehmen</translation>
    </message>
    <message>
        <source>Capture and localize while the robot is out of the camera&apos;s view (from the step marked view_clear): perception hides behind motion.</source>
        <translation>Aufnehmen und lokalisieren, während der Roboter außerhalb der Kamerasicht ist (ab dem mit view_clear markierten Schritt): die Wahrnehmung läuft während der Bewegung.</translation>
    </message>
    <message>
        <source>Shake the bin when nothing can be picked</source>
        <translation>Behälter rütteln, wenn nichts gegriffen werden kann</translation>
    </message>
    <message>
        <source>A vibrator on a robot controller output shakes the pile when parts are found but none has a grasp left, or parts lie in the bin that the localizer does not find.</source>
        <translation>Ein Rüttler an einem Ausgang der Robotersteuerung lockert den Haufen, wenn Teile gefunden werden, aber keines mehr greifbar ist, oder wenn Teile im Behälter liegen, die die Lokalisierung nicht findet.</translation>
    </message>
    <message>
        <source>Vibrator output</source>
        <translation>Ausgang des Rüttlers</translation>
    </message>
    <message>
        <source>The robot controller output wired to the vibrator.</source>
        <translation>Der Ausgang der Robotersteuerung, an dem der Rüttler hängt.</translation>
    </message>
    <message>
        <source>Shake duration</source>
        <translation>Rütteldauer</translation>
    </message>
    <message>
        <source>Shakes without a pick before the run ends</source>
        <translation>Rüttelvorgänge ohne Griff bis zum Ende des Laufs</translation>
    </message>
    <message>
        <source>When parts lie in the bin but none is found</source>
        <translation>Wenn Teile im Behälter liegen, aber keines gefunden wird</translation>
    </message>
    <message>
        <source>Such cycles in a row before the run stops</source>
        <translation>Solche Zyklen hintereinander bis zum Halt</translation>
    </message>
    <message>
        <source>Raised area that means the bin is not empty</source>
        <translation>Erhabene Fläche, ab der der Behälter nicht leer ist</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Builds a bin-picking cell and writes its pipeline archive.</source>
        <translation>Richtet eine Bin-Picking-Zelle ein und schreibt ihr Pipeline-Archiv.</translation>
    </message>
    <message>
        <source>Pipeline archive (.pdk) to open.</source>
        <translation>Zu öffnendes Pipeline-Archiv (.pdk).</translation>
    </message>
    <message>
        <source>Write a PNG of every step into DIR and quit.</source>
        <translation>Von jedem Schritt ein PNG in DIR schreiben und beenden.</translation>
    </message>
    <message>
        <source>Load plugins from DIR as well.</source>
        <translation>Plugins zusätzlich aus DIR laden.</translation>
    </message>
</context>
<context>
    <name>pdk::gui::FieldEditor</name>
    <message>
        <source>Choose a file or folder</source>
        <translation>Datei oder Ordner wählen</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <source>roll</source>
        <translation>Rollen</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>Nicken</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>Gieren</translation>
    </message>
    <message>
        <source>values separated by commas</source>
        <translation>durch Kommas getrennte Werte</translation>
    </message>
    <message>
        <source>not set</source>
        <translation>nicht gesetzt</translation>
    </message>
    <message>
        <source>JSON list</source>
        <translation>JSON-Liste</translation>
    </message>
    <message>
        <source>cannot be read as a list: %1</source>
        <translation>lässt sich nicht als Liste lesen: %1</translation>
    </message>
</context>
<context>
    <name>pdk::gui::LogView</name>
    <message>
        <source>Filter text</source>
        <translation>Text filtern</translation>
    </message>
    <message>
        <source>Level:</source>
        <translation>Stufe:</translation>
    </message>
    <message>
        <source>Debug</source>
        <translation>Debug</translation>
    </message>
    <message>
        <source>Info</source>
        <translation>Info</translation>
    </message>
    <message>
        <source>Warning</source>
        <translation>Warnung</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
</context>
<context>
    <name>pdk::gui::SchemaForm</name>
    <message>
        <source>Show advanced parameters</source>
        <translation>Erweiterte Parameter anzeigen</translation>
    </message>
    <message>
        <source>This implementation has no parameters.</source>
        <translation>Diese Implementierung hat keine Parameter.</translation>
    </message>
</context>
<context>
    <name>pdk::monitor</name>
    <message>
        <source>Emergency stop: the robot and the tool are halted</source>
        <translation>Not-Halt: Roboter und Werkzeug sind angehalten</translation>
    </message>
    <message>
        <source>The gripper did not get the part or lost it</source>
        <translation>Der Greifer hat das Teil nicht gegriffen oder verloren</translation>
    </message>
    <message>
        <source>A device reported a fault</source>
        <translation>Ein Gerät hat eine Störung gemeldet</translation>
    </message>
    <message>
        <source>A device does not answer</source>
        <translation>Ein Gerät antwortet nicht</translation>
    </message>
    <message>
        <source>The robot cannot reach the parts that are left</source>
        <translation>Der Roboter erreicht die übrigen Teile nicht</translation>
    </message>
    <message>
        <source>The cell stopped on a fault</source>
        <translation>Die Zelle wurde wegen einer Störung angehalten</translation>
    </message>
    <message>
        <source>Reset and retry</source>
        <translation>Quittieren und wiederholen</translation>
    </message>
    <message>
        <source>Skip the part and go on</source>
        <translation>Teil überspringen und weitermachen</translation>
    </message>
    <message>
        <source>Stop the run</source>
        <translation>Lauf anhalten</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::CycleChart</name>
    <message>
        <source>Cycle time per cycle (cell clock, s)</source>
        <translation>Zykluszeit je Zyklus (Zellenuhr, s)</translation>
    </message>
    <message>
        <source>no cycle yet</source>
        <translation>noch kein Zyklus</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::DevicePanel</name>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Gripper</source>
        <translation>Greifer</translation>
    </message>
    <message>
        <source>3D camera</source>
        <translation>3D-Kamera</translation>
    </message>
    <message>
        <source>2D camera</source>
        <translation>2D-Kamera</translation>
    </message>
    <message>
        <source>&lt;b&gt;Devices&lt;/b&gt;</source>
        <translation>&lt;b&gt;Geräte&lt;/b&gt;</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>verbunden</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>verbindet</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>verloren</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>nicht verbunden</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::EventLogPanel</name>
    <message>
        <source>All events</source>
        <translation>Alle Ereignisse</translation>
    </message>
    <message>
        <source>Faults and warnings</source>
        <translation>Störungen und Warnungen</translation>
    </message>
    <message>
        <source>Cycles and states</source>
        <translation>Zyklen und Zustände</translation>
    </message>
    <message>
        <source>Grasps and motion</source>
        <translation>Griffe und Bewegung</translation>
    </message>
    <message>
        <source>Frames and poses</source>
        <translation>Bilder und Posen</translation>
    </message>
    <message>
        <source>Engine log</source>
        <translation>Engine-Protokoll</translation>
    </message>
    <message>
        <source>Filter text</source>
        <translation>Text filtern</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::FrameImagePanel</name>
    <message>
        <source>no frame yet</source>
        <translation>noch kein Bild</translation>
    </message>
    <message>
        <source>frame %1, %2 x %3</source>
        <translation>Bild %1, %2 × %3</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::MonitorWindow</name>
    <message>
        <source>Run ended: %1 (%2 picks, %3 failed cycles)</source>
        <translation>Lauf beendet: %1 (%2 Griffe, %3 fehlgeschlagene Zyklen)</translation>
    </message>
    <message>
        <source>Ready: press Start to run the cell</source>
        <translation>Bereit: Drücken Sie Start, um die Zelle zu betreiben</translation>
    </message>
    <message>
        <source>The pipeline could not be loaded: %1</source>
        <translation>Die Pipeline konnte nicht geladen werden: %1</translation>
    </message>
    <message>
        <source>PickingDK Monitor</source>
        <translation>PickingDK-Monitor</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Statistik</translation>
    </message>
    <message>
        <source>Event log</source>
        <translation>Ereignisprotokoll</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Wiedergabe</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>Colour the cloud by intensity</source>
        <translation>Punktwolke nach Intensität einfärben</translation>
    </message>
    <message>
        <source>Reset camera</source>
        <translation>Kamera zurücksetzen</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Quittieren</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>Aufzeichnen</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>NOT-HALT</translation>
    </message>
    <message>
        <source>Cannot open &apos;%1&apos;: %2</source>
        <translation>„%1“ lässt sich nicht öffnen: %2</translation>
    </message>
    <message>
        <source>PickingDK Monitor - %1</source>
        <translation>PickingDK-Monitor – %1</translation>
    </message>
    <message>
        <source>Loading the pipeline ...</source>
        <translation>Pipeline wird geladen …</translation>
    </message>
    <message>
        <source>cycle %1</source>
        <translation>Zyklus %1</translation>
    </message>
    <message>
        <source>%1 picks, %2 failed, %3 faults</source>
        <translation>%1 Griffe, %2 fehlgeschlagen, %3 Störungen</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <source>REC</source>
        <translation>REC</translation>
    </message>
    <message>
        <source>The cell is faulted: check it, then press Reset before starting again</source>
        <translation>Die Zelle ist gestört: Prüfen Sie sie und drücken Sie vor dem Neustart auf Quittieren</translation>
    </message>
    <message>
        <source>The cell is faulted: check it, then press Reset before a step</source>
        <translation>Die Zelle ist gestört: Prüfen Sie sie und drücken Sie vor einem Schritt auf Quittieren</translation>
    </message>
    <message>
        <source>Stopping after this cycle ...</source>
        <translation>Halt nach diesem Zyklus …</translation>
    </message>
    <message>
        <source>Fault reset: the cell is ready</source>
        <translation>Störung quittiert: Die Zelle ist bereit</translation>
    </message>
    <message>
        <source>The recording is incomplete: %1</source>
        <translation>Die Aufzeichnung ist unvollständig: %1</translation>
    </message>
    <message>
        <source>Recording saved</source>
        <translation>Aufzeichnung gespeichert</translation>
    </message>
    <message>
        <source>Record into folder</source>
        <translation>In Ordner aufzeichnen</translation>
    </message>
    <message>
        <source>Cannot record: %1</source>
        <translation>Aufzeichnen nicht möglich: %1</translation>
    </message>
    <message>
        <source>Recording frames and events into %1</source>
        <translation>Bilder und Ereignisse werden in %1 aufgezeichnet</translation>
    </message>
    <message>
        <source>Dismiss</source>
        <translation>Ausblenden</translation>
    </message>
    <message>
        <source>The cell is still ending its cycle; try again in a moment</source>
        <translation>Die Zelle beendet noch ihren Zyklus; versuchen Sie es gleich noch einmal</translation>
    </message>
    <message>
        <source>The pipeline script ended</source>
        <translation>Das Pipeline-Skript ist beendet</translation>
    </message>
    <message>
        <source>The pipeline script stopped (exit code %1): see the Script tab</source>
        <translation>Das Pipeline-Skript wurde abgebrochen (Exit-Code %1): siehe Reiter Skript</translation>
    </message>
    <message>
        <source>&apos;%1&apos; was not opened: its pipeline script was not trusted</source>
        <translation>&apos;%1&apos; wurde nicht geöffnet: seinem Pipeline-Skript wurde nicht vertraut</translation>
    </message>
    <message>
        <source>Script</source>
        <translation>Skript</translation>
    </message>
    <message>
        <source>PickingDK Monitor - pipeline script of %1</source>
        <translation>PickingDK Monitor - Pipeline-Skript von %1</translation>
    </message>
    <message>
        <source>Running the pipeline script of &apos;%1&apos; (its own process; the 3D view does not follow it)</source>
        <translation>Das Pipeline-Skript von &apos;%1&apos; läuft (eigener Prozess; die 3D-Ansicht folgt ihm nicht)</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::ParamsEditor</name>
    <message>
        <source>Parameters as JSON; checked against the implementation&apos;s schema on Run</source>
        <translation>Parameter als JSON; beim Start gegen das Schema der Implementierung geprüft</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::ReplayPanel</name>
    <message>
        <source>Open recording...</source>
        <translation>Aufzeichnung öffnen…</translation>
    </message>
    <message>
        <source>no recording</source>
        <translation>keine Aufzeichnung</translation>
    </message>
    <message>
        <source>&lt; Previous</source>
        <translation>&lt; Vorheriges</translation>
    </message>
    <message>
        <source>frame </source>
        <translation>Bild </translation>
    </message>
    <message>
        <source>Next &gt;</source>
        <translation>Weiter &gt;</translation>
    </message>
    <message>
        <source>Localization</source>
        <translation>Lokalisierung</translation>
    </message>
    <message>
        <source>Grasping</source>
        <translation>Griffplanung</translation>
    </message>
    <message>
        <source>Run on this frame</source>
        <translation>Auf diesem Bild ausführen</translation>
    </message>
    <message>
        <source>Open a recording folder</source>
        <translation>Aufzeichnungsordner öffnen</translation>
    </message>
    <message>
        <source>Run failed: %1</source>
        <translation>Lauf fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>frame %1: %2 part(s) localized in %3 s</source>
        <translation>Bild %1: %2 Teil(e) in %3 s lokalisiert</translation>
    </message>
    <message>
        <source>; grasping failed: %1</source>
        <translation>; Griffplanung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>; %1 grasp(s) in %2 s</source>
        <translation>; %1 Griff(e) in %2 s</translation>
    </message>
    <message>
        <source>Cannot open the recording: %1</source>
        <translation>Die Aufzeichnung lässt sich nicht öffnen: %1</translation>
    </message>
    <message>
        <source>%1 (%2 frames)</source>
        <translation>%1 (%2 Bilder)</translation>
    </message>
    <message>
        <source>Cannot read frame %1: %2</source>
        <translation>Bild %1 lässt sich nicht lesen: %2</translation>
    </message>
    <message>
        <source>frame %1 of %2: %3 points</source>
        <translation>Bild %1 von %2: %3 Punkte</translation>
    </message>
    <message>
        <source>Open a recording first</source>
        <translation>Öffnen Sie zuerst eine Aufzeichnung</translation>
    </message>
    <message>
        <source>Fix the parameters first:
%1</source>
        <translation>Bitte zuerst die Parameter korrigieren:
%1</translation>
    </message>
    <message>
        <source>running %1 on frame %2 ...</source>
        <translation>%1 läuft auf Bild %2 …</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::ScriptProcess</name>
    <message>
        <source>a pipeline script is running already</source>
        <translation>ein Pipeline-Skript läuft bereits</translation>
    </message>
    <message>
        <source>cannot start &apos;%1&apos; for the pipeline script: %2</source>
        <translation>&apos;%1&apos; für das Pipeline-Skript kann nicht gestartet werden: %2</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::ScriptTrustDialog</name>
    <message>
        <source>Run the archive&apos;s pipeline script?</source>
        <translation>Das Pipeline-Skript des Archivs ausführen?</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; holds a pipeline script, &lt;tt&gt;pipeline.py&lt;/tt&gt;. It runs with your rights, like any program: trust it only when you have read it and know where the archive comes from. A changed script has another SHA-256 and is asked about again.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; enthält ein Pipeline-Skript, &lt;tt&gt;pipeline.py&lt;/tt&gt;. Es läuft wie jedes Programm mit Ihren Rechten: Vertrauen Sie ihm nur, wenn Sie es gelesen haben und wissen, woher das Archiv kommt. Ein geändertes Skript hat einen anderen SHA-256 und wird erneut abgefragt.</translation>
    </message>
    <message>
        <source>SHA-256 of pipeline.py:</source>
        <translation>SHA-256 von pipeline.py:</translation>
    </message>
    <message>
        <source>Trust and run</source>
        <translation>Vertrauen und ausführen</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::StatisticsPanel</name>
    <message>
        <source>Cycle</source>
        <translation>Zyklus</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Cycle s</source>
        <translation>Zyklus s</translation>
    </message>
    <message>
        <source>Capture s</source>
        <translation>Aufnahme s</translation>
    </message>
    <message>
        <source>Localize s</source>
        <translation>Lokalisieren s</translation>
    </message>
    <message>
        <source>Grasp s</source>
        <translation>Greifen s</translation>
    </message>
    <message>
        <source>Plan s</source>
        <translation>Planen s</translation>
    </message>
    <message>
        <source>Motion s</source>
        <translation>Bewegung s</translation>
    </message>
    <message>
        <source>Poses</source>
        <translation>Posen</translation>
    </message>
    <message>
        <source>%1 cycles, %2 picks, %3 failed, %4 faults</source>
        <translation>%1 Zyklen, %2 Griffe, %3 fehlgeschlagen, %4 Störungen</translation>
    </message>
    <message>
        <source> | %1 s per pick, %2 picks/h</source>
        <translation> | %1 s pro Griff, %2 Griffe/h</translation>
    </message>
    <message>
        <source> | compute %1 s</source>
        <translation> | Rechenzeit %1 s</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::DeviceTestPanel</name>
    <message>
        <source>Test connection</source>
        <translation>Verbindung testen</translation>
    </message>
    <message>
        <source>Connects to the device with the parameters above, reads its state and disconnects again.</source>
        <translation>Verbindet sich mit den Parametern oben mit dem Gerät, liest seinen Zustand und trennt die Verbindung wieder.</translation>
    </message>
    <message>
        <source>Not connected: the device did not answer within %1 s. Check that it is on and wired and its address above, then test again.</source>
        <translation>Nicht verbunden: Das Gerät hat nicht innerhalb von %1 s geantwortet. Prüfen Sie, ob es eingeschaltet und verkabelt ist und seine Adresse oben stimmt, und testen Sie dann erneut.</translation>
    </message>
    <message>
        <source>Connecting to %1 at %2 ...</source>
        <translation>Verbinde mit %1 unter %2 …</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::EnvironmentPage</name>
    <message>
        <source>Add CAD model…</source>
        <translation>CAD-Modell hinzufügen…</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Environment models (optional):</source>
        <translation>Umgebungsmodelle (optional):</translation>
    </message>
    <message>
        <source>Environment CAD model</source>
        <translation>CAD-Modell der Umgebung</translation>
    </message>
    <message>
        <source>Environment</source>
        <translation>Umgebung</translation>
    </message>
    <message>
        <source>Add the fixed surroundings of the robot (STL, OBJ, DAE or PLY): tables, fences, conveyors. The planner avoids them.</source>
        <translation>Fügen Sie die feste Umgebung des Roboters hinzu (STL, OBJ, DAE oder PLY): Tische, Zäune, Förderbänder. Der Planer weicht ihnen aus.</translation>
    </message>
    <message>
        <source>Add an environment model</source>
        <translation>Umgebungsmodell hinzufügen</translation>
    </message>
    <message>
        <source>Remove an environment model</source>
        <translation>Umgebungsmodell entfernen</translation>
    </message>
    <message>
        <source>Place an environment model</source>
        <translation>Umgebungsmodell platzieren</translation>
    </message>
    <message>
        <source>The environment model %1 is missing; add it again.</source>
        <translation>Das Umgebungsmodell %1 fehlt; fügen Sie es erneut hinzu.</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::GraspPage</name>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>x (mm)</source>
        <translation>x (mm)</translation>
    </message>
    <message>
        <source>y (mm)</source>
        <translation>y (mm)</translation>
    </message>
    <message>
        <source>z (mm)</source>
        <translation>z (mm)</translation>
    </message>
    <message>
        <source>approach x</source>
        <translation>Anfahrt x</translation>
    </message>
    <message>
        <source>approach y</source>
        <translation>Anfahrt y</translation>
    </message>
    <message>
        <source>approach z</source>
        <translation>Anfahrt z</translation>
    </message>
    <message>
        <source>distance (mm)</source>
        <translation>Abstand (mm)</translation>
    </message>
    <message>
        <source>tilt tol. (°)</source>
        <translation>Neigungstol. (°)</translation>
    </message>
    <message>
        <source>rotation tol. (°)</source>
        <translation>Drehtol. (°)</translation>
    </message>
    <message>
        <source>priority</source>
        <translation>Priorität</translation>
    </message>
    <message>
        <source>Remove grasp point</source>
        <translation>Greifpunkt entfernen</translation>
    </message>
    <message>
        <source>n-fold rotational symmetry about the part&apos;s z axis (1: none).</source>
        <translation>n-zählige Drehsymmetrie um die z-Achse des Teils (1: keine).</translation>
    </message>
    <message>
        <source>Body of revolution about z</source>
        <translation>Rotationskörper um z</translation>
    </message>
    <message>
        <source>Symmetry order about z:</source>
        <translation>Symmetrieordnung um z:</translation>
    </message>
    <message>
        <source>Grasp points</source>
        <translation>Greifpunkte</translation>
    </message>
    <message>
        <source>Add a grasp point</source>
        <translation>Greifpunkt hinzufügen</translation>
    </message>
    <message>
        <source>Remove a grasp point</source>
        <translation>Greifpunkt entfernen</translation>
    </message>
    <message>
        <source>Row %1: &apos;%2&apos; is not a number.</source>
        <translation>Zeile %1: „%2“ ist keine Zahl.</translation>
    </message>
    <message>
        <source>Edit a grasp point</source>
        <translation>Greifpunkt bearbeiten</translation>
    </message>
    <message>
        <source>Edit the part&apos;s symmetry</source>
        <translation>Symmetrie des Teils bearbeiten</translation>
    </message>
    <message>
        <source>Add at least one grasp point: click on the part in the 3D view.</source>
        <translation>Fügen Sie mindestens einen Greifpunkt hinzu: Klicken Sie in der 3D-Ansicht auf das Teil.</translation>
    </message>
    <message>
        <source>Click on the part&apos;s surface to add a grasp point there; the tool approaches against the surface normal and is drawn where it would hold the part. Edit the values in the table.</source>
        <translation>Klicken Sie auf die Oberfläche des Teils, um dort einen Greifpunkt zu setzen; das Werkzeug fährt gegen die Flächennormale an und wird so gezeichnet, wie es das Teil halten würde. Die Werte bearbeiten Sie in der Tabelle.</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::PosesPage</name>
    <message>
        <source>Home pose</source>
        <translation>Grundstellung</translation>
    </message>
    <message>
        <source>Drop pose</source>
        <translation>Ablagepose</translation>
    </message>
    <message>
        <source>Copy home to drop</source>
        <translation>Grundstellung als Ablage übernehmen</translation>
    </message>
    <message>
        <source>Copy the home pose to the drop pose</source>
        <translation>Grundstellung in die Ablagepose kopieren</translation>
    </message>
    <message>
        <source>Home and drop poses</source>
        <translation>Grundstellung und Ablage</translation>
    </message>
    <message>
        <source>Choose a robot first.</source>
        <translation>Wählen Sie zuerst einen Roboter.</translation>
    </message>
    <message>
        <source>Jog the home pose</source>
        <translation>Grundstellung verfahren</translation>
    </message>
    <message>
        <source>Jog the drop pose</source>
        <translation>Ablagepose verfahren</translation>
    </message>
    <message>
        <source>TCP: x %1 mm, y %2 mm, z %3 mm; roll %4°, pitch %5°, yaw %6°</source>
        <translation>TCP: x %1 mm, y %2 mm, z %3 mm; Rollen %4°, Nicken %5°, Gieren %6°</translation>
    </message>
    <message>
        <source>Choose a robot first (previous step).</source>
        <translation>Wählen Sie zuerst einen Roboter (vorheriger Schritt).</translation>
    </message>
    <message>
        <source>The %1 has %2 joint values, the robot has %3 joints.</source>
        <translation>%1 hat %2 Gelenkwerte, der Roboter hat %3 Gelenke.</translation>
    </message>
    <message>
        <source>The %1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>home pose</source>
        <translation>Die Grundstellung</translation>
    </message>
    <message>
        <source>drop pose</source>
        <translation>Die Ablagepose</translation>
    </message>
    <message>
        <source>Jog the joints, or drag the TCP sphere in the 3D view, to the home pose (clear of the bin and the camera&apos;s view) and to the pose where the part is dropped.</source>
        <translation>Verfahren Sie die Gelenke oder ziehen Sie die TCP-Kugel in der 3D-Ansicht in die Grundstellung (frei von Behälter und Kamerasicht) und in die Pose, in der das Teil abgelegt wird.</translation>
    </message>
    <message>
        <source>The robot cannot reach the TCP at x %1 mm, y %2 mm, z %3 mm with this orientation (%4). The joints stay as they were.</source>
        <translation>Der Roboter kann den TCP bei x %1 mm, y %2 mm, z %3 mm in dieser Orientierung nicht erreichen (%4). Die Gelenke bleiben, wie sie waren.</translation>
    </message>
    <message>
        <source>Drag the home pose</source>
        <translation>Grundstellung ziehen</translation>
    </message>
    <message>
        <source>Drag the drop pose</source>
        <translation>Ablagepose ziehen</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::ReachPanel</name>
    <message>
        <source>Check reach</source>
        <translation>Reichweite prüfen</translation>
    </message>
    <message>
        <source>Tries a top-down pick at 100 points over the bin floor (inverse kinematics and collisions) and draws them: green reachable, red not.</source>
        <translation>Versucht an 100 Punkten über dem Behälterboden einen Griff von oben (inverse Kinematik und Kollisionen) und zeichnet sie: grün erreichbar, rot nicht.</translation>
    </message>
    <message>
        <source>Choose the robot first (next page), then come back to check the reach.</source>
        <translation>Wählen Sie zuerst den Roboter (nächste Seite) und prüfen Sie dann hier die Reichweite.</translation>
    </message>
    <message>
        <source>The reach cannot be checked: %1</source>
        <translation>Die Reichweite kann nicht geprüft werden: %1</translation>
    </message>
    <message>
        <source>All %1 pick positions over the bin floor are reachable from above.</source>
        <translation>Alle %1 Griffpositionen über dem Behälterboden sind von oben erreichbar.</translation>
    </message>
    <message>
        <source>%1 of %2 pick positions reachable from above; the red ones are not (first: %3). Move the bin or the robot.</source>
        <translation>%1 von %2 Griffpositionen von oben erreichbar; die roten nicht (erste: %3). Verschieben Sie den Behälter oder den Roboter.</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::RobotPage</name>
    <message>
        <source>(no robot)</source>
        <translation>(kein Roboter)</translation>
    </message>
    <message>
        <source>Load URDF from disk…</source>
        <translation>URDF von der Festplatte laden…</translation>
    </message>
    <message>
        <source>Robot model:</source>
        <translation>Robotermodell:</translation>
    </message>
    <message>
        <source>Robot description</source>
        <translation>Roboterbeschreibung</translation>
    </message>
    <message>
        <source>URDF (*.urdf *.xml)</source>
        <translation>URDF (*.urdf *.xml)</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Choose a bundled robot or load a URDF, then place its base in the cell.</source>
        <translation>Wählen Sie einen mitgelieferten Roboter oder laden Sie eine URDF und platzieren Sie dann seine Basis in der Zelle.</translation>
    </message>
    <message>
        <source>Remove the robot</source>
        <translation>Roboter entfernen</translation>
    </message>
    <message>
        <source>This URDF cannot be used: %1</source>
        <translation>Diese URDF ist nicht verwendbar: %1</translation>
    </message>
    <message>
        <source>Choose the robot</source>
        <translation>Roboter wählen</translation>
    </message>
    <message>
        <source>Place the robot</source>
        <translation>Roboter platzieren</translation>
    </message>
    <message>
        <source>No robot chosen yet.</source>
        <translation>Noch kein Roboter gewählt.</translation>
    </message>
    <message>
        <source>%1: %2 moving joints, chain %3 → %4</source>
        <translation>%1: %2 bewegliche Gelenke, Kette %3 → %4</translation>
    </message>
    <message>
        <source>The robot does not load: %1</source>
        <translation>Der Roboter lässt sich nicht laden: %1</translation>
    </message>
    <message>
        <source>Choose a robot model.</source>
        <translation>Wählen Sie ein Robotermodell.</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::SectionPage</name>
    <message>
        <source>Edit %1</source>
        <translation>%1 bearbeiten</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::ServicesPage</name>
    <message>
        <source>2D capture</source>
        <translation>2D-Aufnahme</translation>
    </message>
    <message>
        <source>3D capture</source>
        <translation>3D-Aufnahme</translation>
    </message>
    <message>
        <source>Localization</source>
        <translation>Lokalisierung</translation>
    </message>
    <message>
        <source>Grasping</source>
        <translation>Griffplanung</translation>
    </message>
    <message>
        <source>Path planning</source>
        <translation>Bahnplanung</translation>
    </message>
    <message>
        <source>Robot control</source>
        <translation>Robotersteuerung</translation>
    </message>
    <message>
        <source>Gripper control</source>
        <translation>Greifersteuerung</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>Services</source>
        <translation>Dienste</translation>
    </message>
    <message>
        <source>Choose who serves each step of the cycle: a real device or algorithm, or a virtual one that simulates it. The parameters below come from the plugin.</source>
        <translation>Wählen Sie, wer jeden Schritt des Zyklus übernimmt: ein echtes Gerät oder Verfahren oder ein virtuelles, das es simuliert. Die Parameter darunter stammen aus dem Plugin.</translation>
    </message>
    <message>
        <source>%1 (not installed)</source>
        <translation>%1 (nicht installiert)</translation>
    </message>
    <message>
        <source>Not used.</source>
        <translation>Nicht verwendet.</translation>
    </message>
    <message>
        <source>This plugin is not loaded.</source>
        <translation>Dieses Plugin ist nicht geladen.</translation>
    </message>
    <message>
        <source>Choose the %1 plugin</source>
        <translation>Plugin für %1 wählen</translation>
    </message>
    <message>
        <source>Edit the %1 parameters</source>
        <translation>Parameter für %1 bearbeiten</translation>
    </message>
    <message>
        <source>Choose a plugin for %1.</source>
        <translation>Wählen Sie ein Plugin für %1.</translation>
    </message>
    <message>
        <source>%1: the plugin %2 is not installed.</source>
        <translation>%1: Das Plugin %2 ist nicht installiert.</translation>
    </message>
    <message>
        <source>(choose a plugin)</source>
        <translation>(Plugin wählen)</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::StepsPage</name>
    <message>
        <source>Pipeline name:</source>
        <translation>Name der Pipeline:</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source>Motion</source>
        <translation>Bewegung</translation>
    </message>
    <message>
        <source>Tool</source>
        <translation>Werkzeug</translation>
    </message>
    <message>
        <source>Add step</source>
        <translation>Schritt hinzufügen</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>Nach oben</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>Nach unten</translation>
    </message>
    <message>
        <source>Standard cycle</source>
        <translation>Standardzyklus</translation>
    </message>
    <message>
        <source>Cycle settings:</source>
        <translation>Zykluseinstellungen:</translation>
    </message>
    <message>
        <source>Rename the pipeline</source>
        <translation>Pipeline umbenennen</translation>
    </message>
    <message>
        <source>Add a step</source>
        <translation>Schritt hinzufügen</translation>
    </message>
    <message>
        <source>Remove a step</source>
        <translation>Schritt entfernen</translation>
    </message>
    <message>
        <source>Edit the cycle settings</source>
        <translation>Zykluseinstellungen bearbeiten</translation>
    </message>
    <message>
        <source>Action steps</source>
        <translation>Aktionsschritte</translation>
    </message>
    <message>
        <source>The motions of one picking cycle, in order: where the robot goes, how it moves and what the tool does there.</source>
        <translation>Die Bewegungen eines Greifzyklus der Reihe nach: wohin der Roboter fährt, wie er sich bewegt und was das Werkzeug dort tut.</translation>
    </message>
    <message>
        <source>Edit the action steps</source>
        <translation>Aktionsschritte bearbeiten</translation>
    </message>
    <message>
        <source>Reorder the steps</source>
        <translation>Schritte umordnen</translation>
    </message>
    <message>
        <source>Use the standard cycle</source>
        <translation>Standardzyklus verwenden</translation>
    </message>
    <message>
        <source>Recovery:</source>
        <translation>Wiederanlauf:</translation>
    </message>
    <message>
        <source>Edit the recovery settings</source>
        <translation>Wiederanlauf bearbeiten</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::ToolPage</name>
    <message>
        <source>CAD model from disk (enter the TCP below)</source>
        <translation>CAD-Modell von der Festplatte (TCP unten eingeben)</translation>
    </message>
    <message>
        <source>Bundled tool:</source>
        <translation>Mitgeliefertes Werkzeug:</translation>
    </message>
    <message>
        <source>There is no bundled tool &apos;%1&apos;.</source>
        <translation>Es gibt kein mitgeliefertes Werkzeug „%1“.</translation>
    </message>
    <message>
        <source>The bundled tool &apos;%1&apos; is not a valid tool: %2</source>
        <translation>Das mitgelieferte Werkzeug „%1“ ist kein gültiges Werkzeug: %2</translation>
    </message>
    <message>
        <source>Choose the bundled tool %1</source>
        <translation>Mitgeliefertes Werkzeug %1 wählen</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::WizardWindow</name>
    <message>
        <source>&lt; Back</source>
        <translation>&lt; Zurück</translation>
    </message>
    <message>
        <source>Next &gt;</source>
        <translation>Weiter &gt;</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>1. Scene</source>
        <translation>1. Szene</translation>
    </message>
    <message>
        <source>2. Grasp points</source>
        <translation>2. Greifpunkte</translation>
    </message>
    <message>
        <source>3. Plugins</source>
        <translation>3. Plugins</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;New cell</source>
        <translation>&amp;Neue Zelle</translation>
    </message>
    <message>
        <source>&amp;Open archive…</source>
        <translation>Archiv ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;as…</source>
        <translation>Speichern &amp;unter…</translation>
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
        <source>Reset the 3D camera</source>
        <translation>3D-Kamera zurücksetzen</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Speichern</translation>
    </message>
    <message>
        <source>Please fix this before going on:</source>
        <translation>Bitte beheben Sie Folgendes, bevor es weitergeht:</translation>
    </message>
    <message>
        <source>New cell</source>
        <translation>Neue Zelle</translation>
    </message>
    <message>
        <source>%1[*] — PickingDK wizard</source>
        <translation>%1[*] — PickingDK-Assistent</translation>
    </message>
    <message>
        <source>PickingDK wizard</source>
        <translation>PickingDK-Assistent</translation>
    </message>
    <message>
        <source>The archive %1 cannot be opened: %2</source>
        <translation>Das Archiv %1 lässt sich nicht öffnen: %2</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>The archive was not saved, nothing is lost: %1</source>
        <translation>Das Archiv wurde nicht gespeichert, es ist nichts verloren: %1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Save the pipeline archive</source>
        <translation>Pipeline-Archiv speichern</translation>
    </message>
    <message>
        <source>Pipeline archives (*.pdk)</source>
        <translation>Pipeline-Archive (*.pdk)</translation>
    </message>
    <message>
        <source>Open a pipeline archive</source>
        <translation>Pipeline-Archiv öffnen</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>The cell has changes that are not saved. Save them first?</source>
        <translation>Die Zelle hat ungespeicherte Änderungen. Zuerst speichern?</translation>
    </message>
    <message numerus="yes">
        <source>Saved %1, but a run would stop on %n problem(s); fix and save again:
• %2</source>
        <translation>
            <numerusform>%1 gespeichert, aber ein Lauf würde an %n Problem halten; beheben und erneut speichern:
• %2</numerusform>
            <numerusform>%1 gespeichert, aber ein Lauf würde an %n Problemen halten; beheben und erneut speichern:
• %2</numerusform>
        </translation>
    </message>
</context>
</TS>
