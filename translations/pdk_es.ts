<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es" sourcelanguage="en">
<context>
    <name>CellForms</name>
    <message>
        <source>Choose the %1 CAD file.</source>
        <translation>Elija el archivo CAD de %1.</translation>
    </message>
    <message>
        <source>The %1 file %2 is not in the document; choose it again.</source>
        <translation>El archivo %2 de %1 no está en el documento; vuelva a elegirlo.</translation>
    </message>
    <message>
        <source>CAD units</source>
        <translation>Unidades del CAD</translation>
    </message>
    <message>
        <source>The length unit the CAD file is drawn in.</source>
        <translation>La unidad de longitud en la que está dibujado el archivo CAD.</translation>
    </message>
    <message>
        <source>Bin</source>
        <translation>Contenedor</translation>
    </message>
    <message>
        <source>The box the parts lie in: its inner size and where the centre of its inner floor is in the cell.</source>
        <translation>La caja en la que están las piezas: sus medidas interiores y dónde está en la celda el centro de su fondo interior.</translation>
    </message>
    <message>
        <source>Pose of the inner floor centre</source>
        <translation>Pose del centro del fondo interior</translation>
    </message>
    <message>
        <source>Inner size (length, width, height)</source>
        <translation>Medidas interiores (largo, ancho, alto)</translation>
    </message>
    <message>
        <source>Wall thickness</source>
        <translation>Grosor de pared</translation>
    </message>
    <message>
        <source>Floor thickness</source>
        <translation>Grosor del fondo</translation>
    </message>
    <message>
        <source>End-effector</source>
        <translation>Efector final</translation>
    </message>
    <message>
        <source>The tool on the robot&apos;s flange: its kind, its CAD model (flange frame) and the tool centre point (TCP), whose +Z points out of the tool.</source>
        <translation>La herramienta en la brida del robot: su tipo, su modelo CAD (en el sistema de la brida) y el punto central de la herramienta (TCP), cuyo +Z apunta hacia fuera de la herramienta.</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <source>CAD model</source>
        <translation>Modelo CAD</translation>
    </message>
    <message>
        <source>STL, OBJ, DAE or PLY file in the flange frame.</source>
        <translation>Archivo STL, OBJ, DAE o PLY en el sistema de la brida.</translation>
    </message>
    <message>
        <source>TCP in the flange frame</source>
        <translation>TCP en el sistema de la brida</translation>
    </message>
    <message>
        <source>Cup or magnet radius</source>
        <translation>Radio de la ventosa o del imán</translation>
    </message>
    <message>
        <source>Jaw stroke</source>
        <translation>Carrera de las mordazas</translation>
    </message>
    <message>
        <source>Finger thickness</source>
        <translation>Grosor de los dedos</translation>
    </message>
    <message>
        <source>tool</source>
        <translation>la herramienta</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Cámara</translation>
    </message>
    <message>
        <source>The 3D sensor: its pinhole intrinsics in pixels and its pose in the cell (+Z is the viewing direction).</source>
        <translation>El sensor 3D: sus parámetros intrínsecos de cámara estenopeica en píxeles y su pose en la celda (+Z es la dirección de visión).</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modelo</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Ancho</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Alto</translation>
    </message>
    <message>
        <source>Focal length x</source>
        <translation>Distancia focal x</translation>
    </message>
    <message>
        <source>Focal length y</source>
        <translation>Distancia focal y</translation>
    </message>
    <message>
        <source>Principal point x</source>
        <translation>Punto principal x</translation>
    </message>
    <message>
        <source>Principal point y</source>
        <translation>Punto principal y</translation>
    </message>
    <message>
        <source>Intrinsics</source>
        <translation>Parámetros intrínsecos</translation>
    </message>
    <message>
        <source>Pose in the cell</source>
        <translation>Pose en la celda</translation>
    </message>
    <message>
        <source>Projector baseline</source>
        <translation>Línea base del proyector</translation>
    </message>
    <message>
        <source>Enter the camera&apos;s image size and focal lengths.</source>
        <translation>Introduzca el tamaño de imagen y las distancias focales de la cámara.</translation>
    </message>
    <message>
        <source>Part</source>
        <translation>Pieza</translation>
    </message>
    <message>
        <source>The part to pick: its CAD model, the unit it is drawn in and its mass.</source>
        <translation>La pieza que se va a coger: su modelo CAD, la unidad en la que está dibujada y su masa.</translation>
    </message>
    <message>
        <source>STL, OBJ, DAE or PLY file of the part.</source>
        <translation>Archivo STL, OBJ, DAE o PLY de la pieza.</translation>
    </message>
    <message>
        <source>Mass</source>
        <translation>Masa</translation>
    </message>
    <message>
        <source>part</source>
        <translation>la pieza</translation>
    </message>
    <message>
        <source>Size: %1 x %2 x %3 mm</source>
        <translation>Tamaño: %1 x %2 x %3 mm</translation>
    </message>
    <message>
        <source> — very small: is the CAD drawn in another unit?</source>
        <translation> — muy pequeño: ¿está el CAD dibujado en otra unidad?</translation>
    </message>
    <message>
        <source> — very large: is the CAD drawn in another unit?</source>
        <translation> — muy grande: ¿está el CAD dibujado en otra unidad?</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Pose in the cell</source>
        <translation>Pose en la celda</translation>
    </message>
    <message>
        <source>Mounting</source>
        <translation>Montaje</translation>
    </message>
    <message>
        <source>Base pose in the cell</source>
        <translation>Pose de la base en la celda</translation>
    </message>
    <message>
        <source>Base link</source>
        <translation>Eslabón base</translation>
    </message>
    <message>
        <source>Flange link</source>
        <translation>Eslabón de la brida</translation>
    </message>
    <message>
        <source>Grasps tried per cycle</source>
        <translation>Agarres probados por ciclo</translation>
    </message>
    <message>
        <source>Failed cycles before a fault</source>
        <translation>Ciclos fallidos antes de un fallo</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Velocidad</translation>
    </message>
    <message>
        <source>Planning time per motion</source>
        <translation>Tiempo de planificación por movimiento</translation>
    </message>
    <message>
        <source>Clearance above the bin rim</source>
        <translation>Holgura sobre el borde del contenedor</translation>
    </message>
    <message>
        <source>Random seed</source>
        <translation>Semilla aleatoria</translation>
    </message>
    <message>
        <source>Capture the next frame during the drop</source>
        <translation>Capturar la siguiente imagen durante la descarga</translation>
    </message>
    <message>
        <source>Capture and localize while the robot is out of the camera&apos;s view (from the step marked view_clear): perception hides behind motion.</source>
        <translation>Capturar y localizar mientras el robot está fuera de la vista de la cámara (desde el paso marcado view_clear): la percepción se oculta tras el movimiento.</translation>
    </message>
    <message>
        <source>Shake the bin when nothing can be picked</source>
        <translation>Agitar el contenedor cuando no se puede coger nada</translation>
    </message>
    <message>
        <source>A vibrator on a robot controller output shakes the pile when parts are found but none has a grasp left, or parts lie in the bin that the localizer does not find.</source>
        <translation>Un vibrador en una salida del controlador del robot agita la pila cuando se encuentran piezas pero ninguna tiene agarre, o hay piezas en el contenedor que la localización no encuentra.</translation>
    </message>
    <message>
        <source>Vibrator output</source>
        <translation>Salida del vibrador</translation>
    </message>
    <message>
        <source>The robot controller output wired to the vibrator.</source>
        <translation>La salida del controlador del robot conectada al vibrador.</translation>
    </message>
    <message>
        <source>Shake duration</source>
        <translation>Duración de la agitación</translation>
    </message>
    <message>
        <source>Shakes without a pick before the run ends</source>
        <translation>Agitaciones sin agarre antes de terminar</translation>
    </message>
    <message>
        <source>When parts lie in the bin but none is found</source>
        <translation>Cuando hay piezas en el contenedor pero no se encuentra ninguna</translation>
    </message>
    <message>
        <source>Such cycles in a row before the run stops</source>
        <translation>Ciclos así seguidos antes de parar</translation>
    </message>
    <message>
        <source>Raised area that means the bin is not empty</source>
        <translation>Área elevada a partir de la cual el contenedor no está vacío</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Builds a bin-picking cell and writes its pipeline archive.</source>
        <translation>Configura una celda de bin picking y escribe su archivo de pipeline.</translation>
    </message>
    <message>
        <source>Pipeline archive (.pdk) to open.</source>
        <translation>Archivo de pipeline (.pdk) que se abrirá.</translation>
    </message>
    <message>
        <source>Write a PNG of every step into DIR and quit.</source>
        <translation>Guardar un PNG de cada paso en DIR y salir.</translation>
    </message>
    <message>
        <source>Load plugins from DIR as well.</source>
        <translation>Cargar también los plugins de DIR.</translation>
    </message>
</context>
<context>
    <name>pdk::gui::FieldEditor</name>
    <message>
        <source>Choose a file or folder</source>
        <translation>Elegir un archivo o una carpeta</translation>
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
        <translation>alabeo</translation>
    </message>
    <message>
        <source>pitch</source>
        <translation>cabeceo</translation>
    </message>
    <message>
        <source>yaw</source>
        <translation>guiñada</translation>
    </message>
    <message>
        <source>values separated by commas</source>
        <translation>valores separados por comas</translation>
    </message>
    <message>
        <source>not set</source>
        <translation>sin fijar</translation>
    </message>
    <message>
        <source>JSON list</source>
        <translation>lista JSON</translation>
    </message>
    <message>
        <source>cannot be read as a list: %1</source>
        <translation>no se puede leer como lista: %1</translation>
    </message>
</context>
<context>
    <name>pdk::gui::LogView</name>
    <message>
        <source>Filter text</source>
        <translation>Filtrar texto</translation>
    </message>
    <message>
        <source>Level:</source>
        <translation>Nivel:</translation>
    </message>
    <message>
        <source>Debug</source>
        <translation>Depuración</translation>
    </message>
    <message>
        <source>Info</source>
        <translation>Información</translation>
    </message>
    <message>
        <source>Warning</source>
        <translation>Aviso</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Error</translation>
    </message>
</context>
<context>
    <name>pdk::gui::SchemaForm</name>
    <message>
        <source>Show advanced parameters</source>
        <translation>Mostrar parámetros avanzados</translation>
    </message>
    <message>
        <source>This implementation has no parameters.</source>
        <translation>Esta implementación no tiene parámetros.</translation>
    </message>
</context>
<context>
    <name>pdk::monitor</name>
    <message>
        <source>Emergency stop: the robot and the tool are halted</source>
        <translation>Parada de emergencia: el robot y la herramienta están detenidos</translation>
    </message>
    <message>
        <source>The gripper did not get the part or lost it</source>
        <translation>La pinza no cogió la pieza o la perdió</translation>
    </message>
    <message>
        <source>A device reported a fault</source>
        <translation>Un dispositivo ha informado de un fallo</translation>
    </message>
    <message>
        <source>A device does not answer</source>
        <translation>Un dispositivo no responde</translation>
    </message>
    <message>
        <source>The robot cannot reach the parts that are left</source>
        <translation>El robot no alcanza las piezas que quedan</translation>
    </message>
    <message>
        <source>The cell stopped on a fault</source>
        <translation>La celda se detuvo por un fallo</translation>
    </message>
    <message>
        <source>Reset and retry</source>
        <translation>Restablecer y reintentar</translation>
    </message>
    <message>
        <source>Skip the part and go on</source>
        <translation>Omitir la pieza y continuar</translation>
    </message>
    <message>
        <source>Stop the run</source>
        <translation>Detener la ejecución</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::CycleChart</name>
    <message>
        <source>Cycle time per cycle (cell clock, s)</source>
        <translation>Tiempo de ciclo por ciclo (reloj de la celda, s)</translation>
    </message>
    <message>
        <source>no cycle yet</source>
        <translation>todavía ningún ciclo</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::DevicePanel</name>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>Gripper</source>
        <translation>Garra</translation>
    </message>
    <message>
        <source>3D camera</source>
        <translation>Cámara 3D</translation>
    </message>
    <message>
        <source>2D camera</source>
        <translation>Cámara 2D</translation>
    </message>
    <message>
        <source>&lt;b&gt;Devices&lt;/b&gt;</source>
        <translation>&lt;b&gt;Dispositivos&lt;/b&gt;</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>conectado</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>conectando</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>perdido</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>no conectado</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::EventLogPanel</name>
    <message>
        <source>All events</source>
        <translation>Todos los eventos</translation>
    </message>
    <message>
        <source>Faults and warnings</source>
        <translation>Fallos y avisos</translation>
    </message>
    <message>
        <source>Cycles and states</source>
        <translation>Ciclos y estados</translation>
    </message>
    <message>
        <source>Grasps and motion</source>
        <translation>Agarres y movimiento</translation>
    </message>
    <message>
        <source>Frames and poses</source>
        <translation>Fotogramas y poses</translation>
    </message>
    <message>
        <source>Engine log</source>
        <translation>Registro del motor</translation>
    </message>
    <message>
        <source>Filter text</source>
        <translation>Filtrar texto</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::FrameImagePanel</name>
    <message>
        <source>no frame yet</source>
        <translation>todavía ningún fotograma</translation>
    </message>
    <message>
        <source>frame %1, %2 x %3</source>
        <translation>fotograma %1, %2 × %3</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::MonitorWindow</name>
    <message>
        <source>Run ended: %1 (%2 picks, %3 failed cycles)</source>
        <translation>Ejecución terminada: %1 (%2 piezas cogidas, %3 ciclos fallidos)</translation>
    </message>
    <message>
        <source>Ready: press Start to run the cell</source>
        <translation>Listo: pulse Iniciar para poner en marcha la celda</translation>
    </message>
    <message>
        <source>The pipeline could not be loaded: %1</source>
        <translation>No se pudo cargar el pipeline: %1</translation>
    </message>
    <message>
        <source>PickingDK Monitor</source>
        <translation>Monitor de PickingDK</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>Estadísticas</translation>
    </message>
    <message>
        <source>Event log</source>
        <translation>Registro de eventos</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Imagen</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Reproducción</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>Colour the cloud by intensity</source>
        <translation>Colorear la nube por intensidad</translation>
    </message>
    <message>
        <source>Reset camera</source>
        <translation>Restablecer la cámara</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Iniciar</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Paso</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Detener</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Restablecer</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>Grabar</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Velocidad</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>PARADA DE EMERGENCIA</translation>
    </message>
    <message>
        <source>Cannot open &apos;%1&apos;: %2</source>
        <translation>No se puede abrir «%1»: %2</translation>
    </message>
    <message>
        <source>PickingDK Monitor - %1</source>
        <translation>Monitor de PickingDK – %1</translation>
    </message>
    <message>
        <source>Loading the pipeline ...</source>
        <translation>Cargando el pipeline…</translation>
    </message>
    <message>
        <source>cycle %1</source>
        <translation>ciclo %1</translation>
    </message>
    <message>
        <source>%1 picks, %2 failed, %3 faults</source>
        <translation>%1 piezas cogidas, %2 fallidos, %3 fallos</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Reanudar</translation>
    </message>
    <message>
        <source>REC</source>
        <translation>REC</translation>
    </message>
    <message>
        <source>The cell is faulted: check it, then press Reset before starting again</source>
        <translation>La celda tiene un fallo: revísela y pulse Restablecer antes de volver a empezar</translation>
    </message>
    <message>
        <source>The cell is faulted: check it, then press Reset before a step</source>
        <translation>La celda tiene un fallo: revísela y pulse Restablecer antes de dar un paso</translation>
    </message>
    <message>
        <source>Stopping after this cycle ...</source>
        <translation>Deteniendo tras este ciclo…</translation>
    </message>
    <message>
        <source>Fault reset: the cell is ready</source>
        <translation>Fallo restablecido: la celda está lista</translation>
    </message>
    <message>
        <source>The recording is incomplete: %1</source>
        <translation>La grabación está incompleta: %1</translation>
    </message>
    <message>
        <source>Recording saved</source>
        <translation>Grabación guardada</translation>
    </message>
    <message>
        <source>Record into folder</source>
        <translation>Grabar en una carpeta</translation>
    </message>
    <message>
        <source>Cannot record: %1</source>
        <translation>No se puede grabar: %1</translation>
    </message>
    <message>
        <source>Recording frames and events into %1</source>
        <translation>Grabando fotogramas y eventos en %1</translation>
    </message>
    <message>
        <source>Dismiss</source>
        <translation>Descartar</translation>
    </message>
    <message>
        <source>The cell is still ending its cycle; try again in a moment</source>
        <translation>La celda aún está terminando su ciclo; inténtelo de nuevo en un momento</translation>
    </message>
    <message>
        <source>The pipeline script ended</source>
        <translation>El script de pipeline ha terminado</translation>
    </message>
    <message>
        <source>The pipeline script stopped (exit code %1): see the Script tab</source>
        <translation>El script de pipeline se detuvo (código de salida %1): vea la pestaña Script</translation>
    </message>
    <message>
        <source>&apos;%1&apos; was not opened: its pipeline script was not trusted</source>
        <translation>&apos;%1&apos; no se abrió: no se confió en su script de pipeline</translation>
    </message>
    <message>
        <source>Script</source>
        <translation>Script</translation>
    </message>
    <message>
        <source>PickingDK Monitor - pipeline script of %1</source>
        <translation>PickingDK Monitor - script de pipeline de %1</translation>
    </message>
    <message>
        <source>Running the pipeline script of &apos;%1&apos; (its own process; the 3D view does not follow it)</source>
        <translation>Ejecutando el script de pipeline de &apos;%1&apos; (en su propio proceso; la vista 3D no lo sigue)</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::ParamsEditor</name>
    <message>
        <source>Parameters as JSON; checked against the implementation&apos;s schema on Run</source>
        <translation>Parámetros en JSON; se comprueban con el esquema de la implementación al ejecutar</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::ReplayPanel</name>
    <message>
        <source>Open recording...</source>
        <translation>Abrir grabación…</translation>
    </message>
    <message>
        <source>no recording</source>
        <translation>sin grabación</translation>
    </message>
    <message>
        <source>&lt; Previous</source>
        <translation>&lt; Anterior</translation>
    </message>
    <message>
        <source>frame </source>
        <translation>fotograma </translation>
    </message>
    <message>
        <source>Next &gt;</source>
        <translation>Siguiente &gt;</translation>
    </message>
    <message>
        <source>Localization</source>
        <translation>Localización</translation>
    </message>
    <message>
        <source>Grasping</source>
        <translation>Agarre</translation>
    </message>
    <message>
        <source>Run on this frame</source>
        <translation>Ejecutar con este fotograma</translation>
    </message>
    <message>
        <source>Open a recording folder</source>
        <translation>Abrir una carpeta de grabación</translation>
    </message>
    <message>
        <source>Run failed: %1</source>
        <translation>La ejecución falló: %1</translation>
    </message>
    <message>
        <source>frame %1: %2 part(s) localized in %3 s</source>
        <translation>fotograma %1: %2 pieza(s) localizada(s) en %3 s</translation>
    </message>
    <message>
        <source>; grasping failed: %1</source>
        <translation>; el agarre falló: %1</translation>
    </message>
    <message>
        <source>; %1 grasp(s) in %2 s</source>
        <translation>; %1 agarre(s) en %2 s</translation>
    </message>
    <message>
        <source>Cannot open the recording: %1</source>
        <translation>No se puede abrir la grabación: %1</translation>
    </message>
    <message>
        <source>%1 (%2 frames)</source>
        <translation>%1 (%2 fotogramas)</translation>
    </message>
    <message>
        <source>Cannot read frame %1: %2</source>
        <translation>No se puede leer el fotograma %1: %2</translation>
    </message>
    <message>
        <source>frame %1 of %2: %3 points</source>
        <translation>fotograma %1 de %2: %3 puntos</translation>
    </message>
    <message>
        <source>Open a recording first</source>
        <translation>Abra primero una grabación</translation>
    </message>
    <message>
        <source>Fix the parameters first:
%1</source>
        <translation>Corrija primero los parámetros:
%1</translation>
    </message>
    <message>
        <source>running %1 on frame %2 ...</source>
        <translation>ejecutando %1 con el fotograma %2…</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::ScriptProcess</name>
    <message>
        <source>a pipeline script is running already</source>
        <translation>ya se está ejecutando un script de pipeline</translation>
    </message>
    <message>
        <source>cannot start &apos;%1&apos; for the pipeline script: %2</source>
        <translation>no se puede iniciar &apos;%1&apos; para el script de pipeline: %2</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::ScriptTrustDialog</name>
    <message>
        <source>Run the archive&apos;s pipeline script?</source>
        <translation>¿Ejecutar el script de pipeline del archivo?</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; holds a pipeline script, &lt;tt&gt;pipeline.py&lt;/tt&gt;. It runs with your rights, like any program: trust it only when you have read it and know where the archive comes from. A changed script has another SHA-256 and is asked about again.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; contiene un script de pipeline, &lt;tt&gt;pipeline.py&lt;/tt&gt;. Se ejecuta con sus permisos, como cualquier programa: confíe en él solo si lo ha leído y sabe de dónde viene el archivo. Un script modificado tiene otro SHA-256 y se vuelve a preguntar.</translation>
    </message>
    <message>
        <source>SHA-256 of pipeline.py:</source>
        <translation>SHA-256 de pipeline.py:</translation>
    </message>
    <message>
        <source>Trust and run</source>
        <translation>Confiar y ejecutar</translation>
    </message>
</context>
<context>
    <name>pdk::monitor::StatisticsPanel</name>
    <message>
        <source>Cycle</source>
        <translation>Ciclo</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>Cycle s</source>
        <translation>Ciclo s</translation>
    </message>
    <message>
        <source>Capture s</source>
        <translation>Captura s</translation>
    </message>
    <message>
        <source>Localize s</source>
        <translation>Localizar s</translation>
    </message>
    <message>
        <source>Grasp s</source>
        <translation>Agarre s</translation>
    </message>
    <message>
        <source>Plan s</source>
        <translation>Planificar s</translation>
    </message>
    <message>
        <source>Motion s</source>
        <translation>Movimiento s</translation>
    </message>
    <message>
        <source>Poses</source>
        <translation>Poses</translation>
    </message>
    <message>
        <source>%1 cycles, %2 picks, %3 failed, %4 faults</source>
        <translation>%1 ciclos, %2 piezas cogidas, %3 fallidos, %4 fallos</translation>
    </message>
    <message>
        <source> | %1 s per pick, %2 picks/h</source>
        <translation> | %1 s por pieza, %2 piezas/h</translation>
    </message>
    <message>
        <source> | compute %1 s</source>
        <translation> | cálculo %1 s</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::DeviceTestPanel</name>
    <message>
        <source>Test connection</source>
        <translation>Probar conexión</translation>
    </message>
    <message>
        <source>Connects to the device with the parameters above, reads its state and disconnects again.</source>
        <translation>Se conecta al dispositivo con los parámetros de arriba, lee su estado y se desconecta de nuevo.</translation>
    </message>
    <message>
        <source>Not connected: the device did not answer within %1 s. Check that it is on and wired and its address above, then test again.</source>
        <translation>No conectado: el dispositivo no respondió en %1 s. Compruebe que está encendido y cableado y su dirección arriba, y pruebe de nuevo.</translation>
    </message>
    <message>
        <source>Connecting to %1 at %2 ...</source>
        <translation>Conectando con %1 en %2 …</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::EnvironmentPage</name>
    <message>
        <source>Add CAD model…</source>
        <translation>Añadir modelo CAD…</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Quitar</translation>
    </message>
    <message>
        <source>Environment models (optional):</source>
        <translation>Modelos del entorno (opcional):</translation>
    </message>
    <message>
        <source>Environment CAD model</source>
        <translation>Modelo CAD del entorno</translation>
    </message>
    <message>
        <source>Environment</source>
        <translation>Entorno</translation>
    </message>
    <message>
        <source>Add the fixed surroundings of the robot (STL, OBJ, DAE or PLY): tables, fences, conveyors. The planner avoids them.</source>
        <translation>Añada el entorno fijo del robot (STL, OBJ, DAE o PLY): mesas, vallas, cintas transportadoras. El planificador los evita.</translation>
    </message>
    <message>
        <source>Add an environment model</source>
        <translation>Añadir un modelo del entorno</translation>
    </message>
    <message>
        <source>Remove an environment model</source>
        <translation>Quitar un modelo del entorno</translation>
    </message>
    <message>
        <source>Place an environment model</source>
        <translation>Colocar un modelo del entorno</translation>
    </message>
    <message>
        <source>The environment model %1 is missing; add it again.</source>
        <translation>Falta el modelo del entorno %1; vuelva a añadirlo.</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::GraspPage</name>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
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
        <translation>aproximación x</translation>
    </message>
    <message>
        <source>approach y</source>
        <translation>aproximación y</translation>
    </message>
    <message>
        <source>approach z</source>
        <translation>aproximación z</translation>
    </message>
    <message>
        <source>distance (mm)</source>
        <translation>distancia (mm)</translation>
    </message>
    <message>
        <source>tilt tol. (°)</source>
        <translation>tol. inclinación (°)</translation>
    </message>
    <message>
        <source>rotation tol. (°)</source>
        <translation>tol. giro (°)</translation>
    </message>
    <message>
        <source>priority</source>
        <translation>prioridad</translation>
    </message>
    <message>
        <source>Remove grasp point</source>
        <translation>Quitar punto de agarre</translation>
    </message>
    <message>
        <source>n-fold rotational symmetry about the part&apos;s z axis (1: none).</source>
        <translation>Simetría de rotación de orden n alrededor del eje z de la pieza (1: ninguna).</translation>
    </message>
    <message>
        <source>Body of revolution about z</source>
        <translation>Cuerpo de revolución alrededor de z</translation>
    </message>
    <message>
        <source>Symmetry order about z:</source>
        <translation>Orden de simetría alrededor de z:</translation>
    </message>
    <message>
        <source>Grasp points</source>
        <translation>Puntos de agarre</translation>
    </message>
    <message>
        <source>Add a grasp point</source>
        <translation>Añadir un punto de agarre</translation>
    </message>
    <message>
        <source>Remove a grasp point</source>
        <translation>Quitar un punto de agarre</translation>
    </message>
    <message>
        <source>Row %1: &apos;%2&apos; is not a number.</source>
        <translation>Fila %1: «%2» no es un número.</translation>
    </message>
    <message>
        <source>Edit a grasp point</source>
        <translation>Editar un punto de agarre</translation>
    </message>
    <message>
        <source>Edit the part&apos;s symmetry</source>
        <translation>Editar la simetría de la pieza</translation>
    </message>
    <message>
        <source>Add at least one grasp point: click on the part in the 3D view.</source>
        <translation>Añada al menos un punto de agarre: haga clic en la pieza en la vista 3D.</translation>
    </message>
    <message>
        <source>Click on the part&apos;s surface to add a grasp point there; the tool approaches against the surface normal and is drawn where it would hold the part. Edit the values in the table.</source>
        <translation>Haga clic en la superficie de la pieza para añadir allí un punto de agarre; la herramienta se aproxima en contra de la normal de la superficie y se dibuja donde sujetaría la pieza. Edite los valores en la tabla.</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::PosesPage</name>
    <message>
        <source>Home pose</source>
        <translation>Posición de reposo</translation>
    </message>
    <message>
        <source>Drop pose</source>
        <translation>Pose de depósito</translation>
    </message>
    <message>
        <source>Copy home to drop</source>
        <translation>Copiar reposo a depósito</translation>
    </message>
    <message>
        <source>Copy the home pose to the drop pose</source>
        <translation>Copiar la posición de reposo a la pose de depósito</translation>
    </message>
    <message>
        <source>Home and drop poses</source>
        <translation>Reposo y depósito</translation>
    </message>
    <message>
        <source>Choose a robot first.</source>
        <translation>Elija primero un robot.</translation>
    </message>
    <message>
        <source>Jog the home pose</source>
        <translation>Mover la posición de reposo</translation>
    </message>
    <message>
        <source>Jog the drop pose</source>
        <translation>Mover la pose de depósito</translation>
    </message>
    <message>
        <source>TCP: x %1 mm, y %2 mm, z %3 mm; roll %4°, pitch %5°, yaw %6°</source>
        <translation>TCP: x %1 mm, y %2 mm, z %3 mm; alabeo %4°, cabeceo %5°, guiñada %6°</translation>
    </message>
    <message>
        <source>Choose a robot first (previous step).</source>
        <translation>Elija primero un robot (paso anterior).</translation>
    </message>
    <message>
        <source>The %1 has %2 joint values, the robot has %3 joints.</source>
        <translation>%1 tiene %2 valores articulares; el robot tiene %3 articulaciones.</translation>
    </message>
    <message>
        <source>The %1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>home pose</source>
        <translation>La posición de reposo</translation>
    </message>
    <message>
        <source>drop pose</source>
        <translation>La pose de depósito</translation>
    </message>
    <message>
        <source>Jog the joints, or drag the TCP sphere in the 3D view, to the home pose (clear of the bin and the camera&apos;s view) and to the pose where the part is dropped.</source>
        <translation>Mueva las articulaciones, o arrastre la esfera del TCP en la vista 3D, a la posición de reposo (libre del contenedor y de la vista de la cámara) y a la pose donde se deja la pieza.</translation>
    </message>
    <message>
        <source>The robot cannot reach the TCP at x %1 mm, y %2 mm, z %3 mm with this orientation (%4). The joints stay as they were.</source>
        <translation>El robot no puede alcanzar el TCP en x %1 mm, y %2 mm, z %3 mm con esta orientación (%4). Las articulaciones se quedan como estaban.</translation>
    </message>
    <message>
        <source>Drag the home pose</source>
        <translation>Arrastrar la posición de reposo</translation>
    </message>
    <message>
        <source>Drag the drop pose</source>
        <translation>Arrastrar la pose de depósito</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::ReachPanel</name>
    <message>
        <source>Check reach</source>
        <translation>Comprobar alcance</translation>
    </message>
    <message>
        <source>Tries a top-down pick at 100 points over the bin floor (inverse kinematics and collisions) and draws them: green reachable, red not.</source>
        <translation>Prueba un agarre desde arriba en 100 puntos sobre el fondo del contenedor (cinemática inversa y colisiones) y los dibuja: verde alcanzable, rojo no.</translation>
    </message>
    <message>
        <source>Choose the robot first (next page), then come back to check the reach.</source>
        <translation>Elija primero el robot (página siguiente) y vuelva para comprobar el alcance.</translation>
    </message>
    <message>
        <source>The reach cannot be checked: %1</source>
        <translation>No se puede comprobar el alcance: %1</translation>
    </message>
    <message>
        <source>All %1 pick positions over the bin floor are reachable from above.</source>
        <translation>Las %1 posiciones de agarre sobre el fondo del contenedor son alcanzables desde arriba.</translation>
    </message>
    <message>
        <source>%1 of %2 pick positions reachable from above; the red ones are not (first: %3). Move the bin or the robot.</source>
        <translation>%1 de %2 posiciones de agarre alcanzables desde arriba; las rojas no (primera: %3). Mueva el contenedor o el robot.</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::RobotPage</name>
    <message>
        <source>(no robot)</source>
        <translation>(sin robot)</translation>
    </message>
    <message>
        <source>Load URDF from disk…</source>
        <translation>Cargar URDF del disco…</translation>
    </message>
    <message>
        <source>Robot model:</source>
        <translation>Modelo de robot:</translation>
    </message>
    <message>
        <source>Robot description</source>
        <translation>Descripción del robot</translation>
    </message>
    <message>
        <source>URDF (*.urdf *.xml)</source>
        <translation>URDF (*.urdf *.xml)</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>Choose a bundled robot or load a URDF, then place its base in the cell.</source>
        <translation>Elija un robot incluido o cargue un URDF y luego coloque su base en la celda.</translation>
    </message>
    <message>
        <source>Remove the robot</source>
        <translation>Quitar el robot</translation>
    </message>
    <message>
        <source>This URDF cannot be used: %1</source>
        <translation>Este URDF no se puede usar: %1</translation>
    </message>
    <message>
        <source>Choose the robot</source>
        <translation>Elegir el robot</translation>
    </message>
    <message>
        <source>Place the robot</source>
        <translation>Colocar el robot</translation>
    </message>
    <message>
        <source>No robot chosen yet.</source>
        <translation>Todavía no se ha elegido ningún robot.</translation>
    </message>
    <message>
        <source>%1: %2 moving joints, chain %3 → %4</source>
        <translation>%1: %2 articulaciones móviles, cadena %3 → %4</translation>
    </message>
    <message>
        <source>The robot does not load: %1</source>
        <translation>El robot no se puede cargar: %1</translation>
    </message>
    <message>
        <source>Choose a robot model.</source>
        <translation>Elija un modelo de robot.</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::SectionPage</name>
    <message>
        <source>Edit %1</source>
        <translation>Editar %1</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::ServicesPage</name>
    <message>
        <source>2D capture</source>
        <translation>Captura 2D</translation>
    </message>
    <message>
        <source>3D capture</source>
        <translation>Captura 3D</translation>
    </message>
    <message>
        <source>Localization</source>
        <translation>Localización</translation>
    </message>
    <message>
        <source>Grasping</source>
        <translation>Agarre</translation>
    </message>
    <message>
        <source>Path planning</source>
        <translation>Planificación de trayectorias</translation>
    </message>
    <message>
        <source>Robot control</source>
        <translation>Control del robot</translation>
    </message>
    <message>
        <source>Gripper control</source>
        <translation>Control de la pinza</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(ninguno)</translation>
    </message>
    <message>
        <source>Services</source>
        <translation>Servicios</translation>
    </message>
    <message>
        <source>Choose who serves each step of the cycle: a real device or algorithm, or a virtual one that simulates it. The parameters below come from the plugin.</source>
        <translation>Elija quién se encarga de cada paso del ciclo: un dispositivo o algoritmo real, o uno virtual que lo simula. Los parámetros de abajo vienen del plugin.</translation>
    </message>
    <message>
        <source>%1 (not installed)</source>
        <translation>%1 (no instalado)</translation>
    </message>
    <message>
        <source>Not used.</source>
        <translation>No se usa.</translation>
    </message>
    <message>
        <source>This plugin is not loaded.</source>
        <translation>Este plugin no está cargado.</translation>
    </message>
    <message>
        <source>Choose the %1 plugin</source>
        <translation>Elegir el plugin de %1</translation>
    </message>
    <message>
        <source>Edit the %1 parameters</source>
        <translation>Editar los parámetros de %1</translation>
    </message>
    <message>
        <source>Choose a plugin for %1.</source>
        <translation>Elija un plugin para %1.</translation>
    </message>
    <message>
        <source>%1: the plugin %2 is not installed.</source>
        <translation>%1: el plugin %2 no está instalado.</translation>
    </message>
    <message>
        <source>(choose a plugin)</source>
        <translation>(elija un plugin)</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::StepsPage</name>
    <message>
        <source>Pipeline name:</source>
        <translation>Nombre del pipeline:</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Paso</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Destino</translation>
    </message>
    <message>
        <source>Motion</source>
        <translation>Movimiento</translation>
    </message>
    <message>
        <source>Tool</source>
        <translation>Herramienta</translation>
    </message>
    <message>
        <source>Add step</source>
        <translation>Añadir paso</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Quitar</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>Subir</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>Bajar</translation>
    </message>
    <message>
        <source>Standard cycle</source>
        <translation>Ciclo estándar</translation>
    </message>
    <message>
        <source>Cycle settings:</source>
        <translation>Ajustes del ciclo:</translation>
    </message>
    <message>
        <source>Rename the pipeline</source>
        <translation>Renombrar el pipeline</translation>
    </message>
    <message>
        <source>Add a step</source>
        <translation>Añadir un paso</translation>
    </message>
    <message>
        <source>Remove a step</source>
        <translation>Quitar un paso</translation>
    </message>
    <message>
        <source>Edit the cycle settings</source>
        <translation>Editar los ajustes del ciclo</translation>
    </message>
    <message>
        <source>Action steps</source>
        <translation>Pasos de acción</translation>
    </message>
    <message>
        <source>The motions of one picking cycle, in order: where the robot goes, how it moves and what the tool does there.</source>
        <translation>Los movimientos de un ciclo de picking, en orden: adónde va el robot, cómo se mueve y qué hace allí la herramienta.</translation>
    </message>
    <message>
        <source>Edit the action steps</source>
        <translation>Editar los pasos de acción</translation>
    </message>
    <message>
        <source>Reorder the steps</source>
        <translation>Reordenar los pasos</translation>
    </message>
    <message>
        <source>Use the standard cycle</source>
        <translation>Usar el ciclo estándar</translation>
    </message>
    <message>
        <source>Recovery:</source>
        <translation>Recuperación:</translation>
    </message>
    <message>
        <source>Edit the recovery settings</source>
        <translation>Editar la recuperación</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::ToolPage</name>
    <message>
        <source>CAD model from disk (enter the TCP below)</source>
        <translation>Modelo CAD desde el disco (introduzca el TCP abajo)</translation>
    </message>
    <message>
        <source>Bundled tool:</source>
        <translation>Herramienta incluida:</translation>
    </message>
    <message>
        <source>There is no bundled tool &apos;%1&apos;.</source>
        <translation>No hay ninguna herramienta incluida «%1».</translation>
    </message>
    <message>
        <source>The bundled tool &apos;%1&apos; is not a valid tool: %2</source>
        <translation>La herramienta incluida «%1» no es una herramienta válida: %2</translation>
    </message>
    <message>
        <source>Choose the bundled tool %1</source>
        <translation>Elegir la herramienta incluida %1</translation>
    </message>
</context>
<context>
    <name>pdk::wizard::WizardWindow</name>
    <message>
        <source>&lt; Back</source>
        <translation>&lt; Atrás</translation>
    </message>
    <message>
        <source>Next &gt;</source>
        <translation>Siguiente &gt;</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Registro</translation>
    </message>
    <message>
        <source>1. Scene</source>
        <translation>1. Escena</translation>
    </message>
    <message>
        <source>2. Grasp points</source>
        <translation>2. Puntos de agarre</translation>
    </message>
    <message>
        <source>3. Plugins</source>
        <translation>3. Plugins</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>&amp;New cell</source>
        <translation>&amp;Nueva celda</translation>
    </message>
    <message>
        <source>&amp;Open archive…</source>
        <translation>&amp;Abrir archivo…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Abrir &amp;reciente</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Guardar</translation>
    </message>
    <message>
        <source>Save &amp;as…</source>
        <translation>Guardar &amp;como…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>Reset the 3D camera</source>
        <translation>Restablecer la cámara 3D</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Guardar</translation>
    </message>
    <message>
        <source>Please fix this before going on:</source>
        <translation>Corrija lo siguiente antes de continuar:</translation>
    </message>
    <message>
        <source>New cell</source>
        <translation>Nueva celda</translation>
    </message>
    <message>
        <source>%1[*] — PickingDK wizard</source>
        <translation>%1[*] — asistente de PickingDK</translation>
    </message>
    <message>
        <source>PickingDK wizard</source>
        <translation>Asistente de PickingDK</translation>
    </message>
    <message>
        <source>The archive %1 cannot be opened: %2</source>
        <translation>No se puede abrir el archivo %1: %2</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Abierto %1</translation>
    </message>
    <message>
        <source>The archive was not saved, nothing is lost: %1</source>
        <translation>El archivo no se ha guardado; no se ha perdido nada: %1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <source>Save the pipeline archive</source>
        <translation>Guardar el archivo de pipeline</translation>
    </message>
    <message>
        <source>Pipeline archives (*.pdk)</source>
        <translation>Archivos de pipeline (*.pdk)</translation>
    </message>
    <message>
        <source>Open a pipeline archive</source>
        <translation>Abrir un archivo de pipeline</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Cambios sin guardar</translation>
    </message>
    <message>
        <source>The cell has changes that are not saved. Save them first?</source>
        <translation>La celda tiene cambios sin guardar. ¿Guardarlos primero?</translation>
    </message>
    <message numerus="yes">
        <source>Saved %1, but a run would stop on %n problem(s); fix and save again:
• %2</source>
        <translation>
            <numerusform>%1 guardado, pero una ejecución se detendría en %n problema; corríjalo y guarde de nuevo:
• %2</numerusform>
            <numerusform>%1 guardado, pero una ejecución se detendría en %n problemas; corríjalos y guarde de nuevo:
• %2</numerusform>
        </translation>
    </message>
</context>
</TS>
