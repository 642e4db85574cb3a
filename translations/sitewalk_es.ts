<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>sitewalk::ai::stages::AnalysisPipeline</name>
    <message>
        <source>The report could not be written: even one frame of hazard %1 does not fit the report model&apos;s context of %2 tokens. Choose a B4 report model with a larger context in the settings (or with --models report=NAME).</source>
        <translation>No se pudo escribir el informe: ni un solo fotograma del peligro %1 cabe en el contexto del modelo de informes, de %2 tokens. Elija en la configuración un modelo de informes B4 con un contexto mayor (o con --models report=NOMBRE).</translation>
    </message>
    <message>
        <source>The report could not be written: its summary does not fit the report model&apos;s context of %1 tokens. Choose a B4 report model with a larger context in the settings (or with --models report=NAME).</source>
        <translation>No se pudo escribir el informe: su resumen no cabe en el contexto del modelo de informes, de %1 tokens. Elija en la configuración un modelo de informes B4 con un contexto mayor (o con --models report=NOMBRE).</translation>
    </message>
    <message>
        <source>The report model gave no usable finding for hazard %1 (%2). SiteWalk wrote that finding from the frame assessments; check it in the review.</source>
        <translation>El modelo de informes no dio un hallazgo utilizable para el peligro %1 (%2). SiteWalk redactó ese hallazgo a partir de las evaluaciones de los fotogramas; revíselo en la revisión.</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::CameraPanel</name>
    <message>
        <source>Camera</source>
        <translation>Cámara</translation>
    </message>
    <message>
        <source>No camera frame yet</source>
        <translation>Todavía no hay imagen de la cámara</translation>
    </message>
    <message>
        <source>LIVE  frame %1</source>
        <translation>EN VIVO  fotograma %1</translation>
    </message>
    <message>
        <source>%1  severity %2  frame %3  %4</source>
        <translation>%1  gravedad %2  fotograma %3  %4</translation>
    </message>
    <message>
        <source>%1  frame %2  %3</source>
        <translation>%1  fotograma %2  %3</translation>
    </message>
    <message>
        <source>LIVE</source>
        <translation>EN VIVO</translation>
    </message>
    <message>
        <source>Last analysed: %1  frame %2</source>
        <translation>Último: %1  fotograma %2</translation>
    </message>
    <message>
        <source>Last analysed: %1  severity %2  frame %3</source>
        <translation>Último: %1  gravedad %2  fotograma %3</translation>
    </message>
    <message>
        <source>Back to live (Esc)</source>
        <translation>Volver a en vivo (Esc)</translation>
    </message>
    <message>
        <source>Leave review and show the robot&apos;s live camera again</source>
        <translation>Salir de la revisión y volver a mostrar la cámara en vivo del robot</translation>
    </message>
    <message>
        <source>REVIEW</source>
        <translation>REVISIÓN</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::CameraRecorder</name>
    <message>
        <source>Walk-through with %1</source>
        <translation>Recorrido con %1</translation>
    </message>
    <message>
        <source>Cannot create the inspection folder for the walk-through: %1 Choose a folder you can write to, with free space.</source>
        <translation>No se puede crear la carpeta de la inspección para el recorrido: %1 Elija una carpeta en la que pueda escribir y con espacio libre.</translation>
    </message>
    <message>
        <source>The walk-through stopped storing frames: %1 The %2 frame(s) stored so far are kept.</source>
        <translation>El recorrido dejó de guardar fotogramas: %1 Se conservan los %2 fotogramas guardados hasta ahora.</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::ExportMenu</name>
    <message>
        <source>Exported the map to %1</source>
        <translation>Mapa exportado a %1</translation>
    </message>
    <message>
        <source>A map export is already running: wait for it to finish.</source>
        <translation>Ya se está exportando un mapa: espere a que termine.</translation>
    </message>
    <message>
        <source>The inspection cannot be read: %1</source>
        <translation>No se puede leer la inspección: %1</translation>
    </message>
    <message>
        <source>This inspection has no LiDAR map to export. Walk it with SLAM running, or export a report instead.</source>
        <translation>Esta inspección no tiene mapa LiDAR que exportar. Recórrala con el SLAM en marcha, o exporte un informe.</translation>
    </message>
    <message>
        <source>This inspection has no floor plan to export. Walk it with SLAM running, or export a report instead.</source>
        <translation>Esta inspección no tiene plano de planta que exportar. Recórrala con el SLAM en marcha, o exporte un informe.</translation>
    </message>
    <message>
        <source>LAS point clouds (*.las)</source>
        <translation>Nubes de puntos LAS (*.las)</translation>
    </message>
    <message>
        <source>PLY point clouds (*.ply)</source>
        <translation>Nubes de puntos PLY (*.ply)</translation>
    </message>
    <message>
        <source>PCD point clouds (*.pcd)</source>
        <translation>Nubes de puntos PCD (*.pcd)</translation>
    </message>
    <message>
        <source>ROS maps (*.yaml)</source>
        <translation>Mapas de ROS (*.yaml)</translation>
    </message>
    <message>
        <source>PNG images with a world file (*.png)</source>
        <translation>Imágenes PNG con archivo de georreferencia (*.png)</translation>
    </message>
    <message>
        <source>Export the map</source>
        <translation>Exportar el mapa</translation>
    </message>
    <message>
        <source>The map could not be exported: %1</source>
        <translation>No se pudo exportar el mapa: %1</translation>
    </message>
    <message>
        <source>Exporting the map to %1…</source>
        <translation>Exportando el mapa a %1…</translation>
    </message>
    <message>
        <source>Wait</source>
        <translation>Espere</translation>
    </message>
    <message>
        <source>Map as &amp;LAS point cloud…</source>
        <translation>Mapa como nube de puntos &amp;LAS…</translation>
    </message>
    <message>
        <source>Map as PL&amp;Y point cloud…</source>
        <translation>Mapa como nube de puntos PL&amp;Y…</translation>
    </message>
    <message>
        <source>Map as PC&amp;D point cloud…</source>
        <translation>Mapa como nube de puntos PC&amp;D…</translation>
    </message>
    <message>
        <source>Floor plan as &amp;ROS map…</source>
        <translation>Plano de planta como mapa de &amp;ROS…</translation>
    </message>
    <message>
        <source>Floor plan as PN&amp;G with world file…</source>
        <translation>Plano de planta como PN&amp;G con georreferencia…</translation>
    </message>
    <message>
        <source>Exported to %1</source>
        <translation>Exportado a %1</translation>
    </message>
    <message>
        <source>Open an inspection first (File → Open inspection), then export it.</source>
        <translation>Abra primero una inspección (Archivo → Abrir inspección) y después expórtela.</translation>
    </message>
    <message>
        <source>An export is already running: wait for it or cancel it.</source>
        <translation>Ya hay una exportación en curso: espere a que termine o cancélela.</translation>
    </message>
    <message>
        <source>Exporting…</source>
        <translation>Exportando…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Exporting to %1…</source>
        <translation>Exportando a %1…</translation>
    </message>
    <message>
        <source>E&amp;xport</source>
        <translation>E&amp;xportar</translation>
    </message>
    <message>
        <source>&amp;PDF report…</source>
        <translation>Informe &amp;PDF…</translation>
    </message>
    <message>
        <source>&amp;HTML page…</source>
        <translation>Página &amp;HTML…</translation>
    </message>
    <message>
        <source>&amp;Markdown…</source>
        <translation>&amp;Markdown…</translation>
    </message>
    <message>
        <source>&amp;CSV checklist…</source>
        <translation>Lista de comprobación &amp;CSV…</translation>
    </message>
    <message>
        <source>&amp;JSON trace…</source>
        <translation>Traza &amp;JSON…</translation>
    </message>
    <message>
        <source>&amp;BCF issues for BIM tools…</source>
        <translation>Incidencias &amp;BCF para herramientas BIM…</translation>
    </message>
    <message>
        <source>MC&amp;AP recording for Foxglove…</source>
        <translation>Grabación MC&amp;AP para Foxglove…</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::ExportRunner</name>
    <message>
        <source>The export was cancelled.</source>
        <translation>Se canceló la exportación.</translation>
    </message>
    <message>
        <source>The folder %1 does not exist and cannot be made here. Choose another folder for the export.</source>
        <translation>La carpeta %1 no existe y no se puede crear aquí. Elija otra carpeta para la exportación.</translation>
    </message>
    <message>
        <source>SiteWalk cannot write into the folder %1 (%2). Choose a folder you can write to, such as your Documents folder or a USB drive, and export again.</source>
        <translation>SiteWalk no puede escribir en la carpeta %1 (%2). Elija una carpeta en la que pueda escribir, como su carpeta Documentos o una memoria USB, y vuelva a exportar.</translation>
    </message>
    <message>
        <source>The export could not be written to %1: the disk is full (or the file is too big for it). Free some space or choose another drive, then export again.</source>
        <translation>No se pudo escribir la exportación en %1: el disco está lleno (o el archivo es demasiado grande para él). Libere espacio o elija otra unidad y vuelva a exportar.</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::FindingEditor</name>
    <message>
        <source>What you saw on site, who you told, what was agreed</source>
        <translation>Lo que vio en obra, a quién avisó, qué se acordó</translation>
    </message>
    <message>
        <source>Inspector&apos;s notes</source>
        <translation>Notas del inspector</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Abierto</translation>
    </message>
    <message>
        <source>Confirmed</source>
        <translation>Confirmado</translation>
    </message>
    <message>
        <source>False alarm</source>
        <translation>Falsa alarma</translation>
    </message>
    <message>
        <source>Resolved</source>
        <translation>Resuelto</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>desconocido</translation>
    </message>
    <message>
        <source>1 minor ... 5 critical; 4 and 5 are unsafe</source>
        <translation>1 leve ... 5 crítico; 4 y 5 son inseguros</translation>
    </message>
    <message>
        <source>Falls</source>
        <translation>Caídas</translation>
    </message>
    <message>
        <source>Housekeeping</source>
        <translation>Orden y limpieza</translation>
    </message>
    <message>
        <source>PPE</source>
        <translation>EPP</translation>
    </message>
    <message>
        <source>Electrical</source>
        <translation>Eléctrico</translation>
    </message>
    <message>
        <source>Struck-by</source>
        <translation>Golpes por objetos</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>Otro</translation>
    </message>
    <message>
        <source>29 CFR or site policy, e.g. 1926.1053(b)(1), SITE-4(b)</source>
        <translation>29 CFR o norma de la obra, p. ej. 1926.1053(b)(1), SITE-4(b)</translation>
    </message>
    <message>
        <source>frame numbers, e.g. 15, 16</source>
        <translation>números de fotograma, p. ej. 15, 16</translation>
    </message>
    <message>
        <source>YYYY-MM-DD</source>
        <translation>AAAA-MM-DD</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Aplicar</translation>
    </message>
    <message>
        <source>Save the changes now (every change is saved and can be undone)</source>
        <translation>Guardar los cambios ahora (cada cambio se guarda y se puede deshacer)</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Revertir</translation>
    </message>
    <message>
        <source>Title</source>
        <translation>Título</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>Gravedad</translation>
    </message>
    <message>
        <source>Category</source>
        <translation>Categoría</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>Descripción</translation>
    </message>
    <message>
        <source>Citations</source>
        <translation>Citas</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Fotogramas</translation>
    </message>
    <message>
        <source>Corrective action</source>
        <translation>Acción correctiva</translation>
    </message>
    <message>
        <source>Responsible</source>
        <translation>Responsable</translation>
    </message>
    <message>
        <source>Due date</source>
        <translation>Fecha límite</translation>
    </message>
    <message>
        <source>Select a finding to edit it.</source>
        <translation>Seleccione un hallazgo para editarlo.</translation>
    </message>
    <message>
        <source>Added by the inspector</source>
        <translation>Añadido por el inspector</translation>
    </message>
    <message>
        <source>Drafted by the model, edited by the inspector (kept on regeneration)</source>
        <translation>Redactado por el modelo, editado por el inspector (se conserva al regenerar)</translation>
    </message>
    <message>
        <source>Drafted by the model</source>
        <translation>Redactado por el modelo</translation>
    </message>
    <message>
        <source>Give the finding a title.</source>
        <translation>Dé un título al hallazgo.</translation>
    </message>
    <message>
        <source>There is no frame %1 in this inspection.</source>
        <translation>No hay ningún fotograma %1 en esta inspección.</translation>
    </message>
    <message>
        <source>Write the due date as YYYY-MM-DD, or leave it empty.</source>
        <translation>Escriba la fecha límite como AAAA-MM-DD o déjela vacía.</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::FindingsPanel</name>
    <message>
        <source>No report yet. Findings appear here when the report is written.</source>
        <translation>Todavía no hay informe. Los hallazgos aparecen aquí cuando se redacta el informe.</translation>
    </message>
    <message numerus="yes">
        <source>%n finding(s). Select one to trace it.</source>
        <translation>
            <numerusform>%n hallazgo. Selecciónelo para rastrearlo.</numerusform>
            <numerusform>%n hallazgos. Seleccione uno para rastrearlo.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1  %2  (severity %3, %n frame(s))</source>
        <translation>
            <numerusform>%1  %2  (gravedad %3, %n fotograma)</numerusform>
            <numerusform>%1  %2  (gravedad %3, %n fotogramas)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::Fn</name>
    <message>
        <source>Saved.</source>
        <translation>Guardado.</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::HazardBox</name>
    <message>
        <source>Hazard</source>
        <translation>Peligro</translation>
    </message>
    <message>
        <source>%1, held for review</source>
        <translation>%1, pendiente de revisión</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::InspectionReader</name>
    <message>
        <source>This folder is not a SiteWalk inspection (no inspection.sqlite). Choose the folder an inspection was saved in.</source>
        <translation>Esta carpeta no es una inspección de SiteWalk (no contiene inspection.sqlite). Elija la carpeta en la que se guardó una inspección.</translation>
    </message>
    <message>
        <source>Could not open the inspection: %1</source>
        <translation>No se pudo abrir la inspección: %1</translation>
    </message>
    <message>
        <source>No inspection is open.</source>
        <translation>No hay ninguna inspección abierta.</translation>
    </message>
    <message>
        <source>Could not read the inspection: %1</source>
        <translation>No se pudo leer la inspección: %1</translation>
    </message>
    <message>
        <source>Could not trace the frame: %1</source>
        <translation>No se pudo rastrear el fotograma: %1</translation>
    </message>
    <message>
        <source>Could not trace the finding: %1</source>
        <translation>No se pudo rastrear el hallazgo: %1</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::MainWindow</name>
    <message>
        <source>Floor plan</source>
        <translation>Plano de planta</translation>
    </message>
    <message numerus="yes">
        <source>%n model(s)</source>
        <translation>
            <numerusform>%n modelo</numerusform>
            <numerusform>%n modelos</numerusform>
        </translation>
    </message>
    <message>
        <source>not reachable</source>
        <translation>no disponible</translation>
    </message>
    <message>
        <source>checking…</source>
        <translation>comprobando…</translation>
    </message>
    <message>
        <source>SiteWalk</source>
        <translation>SiteWalk</translation>
    </message>
    <message>
        <source>SiteWalk – %1</source>
        <translation>SiteWalk – %1</translation>
    </message>
    <message>
        <source>3D map</source>
        <translation>Mapa 3D</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Cámara</translation>
    </message>
    <message>
        <source>Verdict timeline</source>
        <translation>Línea de tiempo de veredictos</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Informe</translation>
    </message>
    <message>
        <source>Trace</source>
        <translation>Trazabilidad</translation>
    </message>
    <message>
        <source>Mission</source>
        <translation>Misión</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>Safety</source>
        <translation>Seguridad</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>&amp;Robot</source>
        <translation>&amp;Robot</translation>
    </message>
    <message>
        <source>&amp;Mission</source>
        <translation>&amp;Misión</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <source>STOP (Space)</source>
        <translation>PARAR (Espacio)</translation>
    </message>
    <message>
        <source>Emergency stop: the robot stops and its motors go soft. Key: Space</source>
        <translation>Parada de emergencia: el robot se detiene y sus motores quedan sin fuerza. Tecla: Espacio</translation>
    </message>
    <message>
        <source>&amp;New inspection…</source>
        <translation>&amp;Nueva inspección…</translation>
    </message>
    <message>
        <source>&amp;Open inspection…</source>
        <translation>&amp;Abrir inspección…</translation>
    </message>
    <message>
        <source>&amp;Import video…</source>
        <translation>&amp;Importar vídeo…</translation>
    </message>
    <message>
        <source>&amp;Export report…</source>
        <translation>&amp;Exportar informe…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>&amp;Configuración…</translation>
    </message>
    <message>
        <source>&amp;Daylight theme</source>
        <translation>Tema de &amp;luz diurna</translation>
    </message>
    <message>
        <source>&amp;Large controls</source>
        <translation>&amp;Controles grandes</translation>
    </message>
    <message>
        <source>&amp;Reset layout</source>
        <translation>&amp;Restablecer disposición</translation>
    </message>
    <message>
        <source>&amp;Full screen</source>
        <translation>&amp;Pantalla completa</translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation>&amp;Conectar</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>&amp;Desconectar</translation>
    </message>
    <message>
        <source>Stand &amp;up</source>
        <translation>&amp;Levantarse</translation>
    </message>
    <message>
        <source>&amp;Lie down</source>
        <translation>&amp;Tumbarse</translation>
    </message>
    <message>
        <source>&amp;Keyboard teleop</source>
        <translation>&amp;Teleoperación con teclado</translation>
    </message>
    <message>
        <source>Drive with W/A/S/D and Q/E while holding Shift (dead-man key)</source>
        <translation>Conduzca con W/A/S/D y Q/E mientras mantiene pulsada Mayús (tecla de hombre muerto)</translation>
    </message>
    <message>
        <source>&amp;Run route</source>
        <translation>&amp;Ejecutar ruta</translation>
    </message>
    <message>
        <source>&amp;Pause route</source>
        <translation>&amp;Pausar ruta</translation>
    </message>
    <message>
        <source>&amp;Stop route</source>
        <translation>&amp;Detener ruta</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Atajos de teclado</translation>
    </message>
    <message>
        <source>&amp;Diagnostics</source>
        <translation>&amp;Diagnóstico</translation>
    </message>
    <message>
        <source>&amp;About SiteWalk</source>
        <translation>&amp;Acerca de SiteWalk</translation>
    </message>
    <message>
        <source>No translation for language &quot;%1&quot;; keeping the current one.</source>
        <translation>No hay traducción para el idioma «%1»; se mantiene el actual.</translation>
    </message>
    <message>
        <source>Open an inspection folder</source>
        <translation>Abrir una carpeta de inspección</translation>
    </message>
    <message>
        <source>Import a video</source>
        <translation>Importar un vídeo</translation>
    </message>
    <message>
        <source>Videos (*.mp4 *.mov *.avi *.mkv);;All files (*)</source>
        <translation>Vídeos (*.mp4 *.mov *.avi *.mkv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Keyboard teleop on: hold Shift and use W/A/S/D, Q/E.</source>
        <translation>Teleoperación con teclado activada: mantenga Mayús y use W/A/S/D, Q/E.</translation>
    </message>
    <message>
        <source>Keyboard teleop off.</source>
        <translation>Teleoperación con teclado desactivada.</translation>
    </message>
    <message>
        <source>About SiteWalk</source>
        <translation>Acerca de SiteWalk</translation>
    </message>
    <message>
        <source>&lt;h3&gt;SiteWalk %1&lt;/h3&gt;&lt;p&gt;Construction-site safety inspection with a Unitree Go2: map, camera, per-frame verdicts and a traceable report.&lt;/p&gt;&lt;p&gt;Build %2&lt;/p&gt;</source>
        <translation>&lt;h3&gt;SiteWalk %1&lt;/h3&gt;&lt;p&gt;Inspección de seguridad en obras con un Unitree Go2: mapa, cámara, veredictos por fotograma y un informe trazable.&lt;/p&gt;&lt;p&gt;Compilación %2&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Goal noted. Connect a robot to drive there.</source>
        <translation>Objetivo anotado. Conecte un robot para ir hasta allí.</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>Abriendo %1…</translation>
    </message>
    <message numerus="yes">
        <source>Opened %1: %n frame(s)</source>
        <translation>
            <numerusform>Abierta %1: %n fotograma</numerusform>
            <numerusform>Abierta %1: %n fotogramas</numerusform>
        </translation>
    </message>
    <message>
        <source>Choose the folder of the inspection to open.</source>
        <translation>Elija la carpeta de la inspección que desea abrir.</translation>
    </message>
    <message>
        <source>No robot link is built into this program.</source>
        <translation>Este programa no incluye ningún enlace con el robot.</translation>
    </message>
    <message>
        <source>Connected to %1</source>
        <translation>Conectado a %1</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fallido</translation>
    </message>
    <message>
        <source>Could not connect to the robot: %1</source>
        <translation>No se pudo conectar con el robot: %1</translation>
    </message>
    <message>
        <source>Could not connect to the robot.

%1</source>
        <translation>No se pudo conectar con el robot.

%1</translation>
    </message>
    <message>
        <source>Robot alarm: %1</source>
        <translation>Alarma del robot: %1</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 falló: %2</translation>
    </message>
    <message>
        <source>Emergency stop: the robot is stopped and its motors are soft.</source>
        <translation>Parada de emergencia: el robot está detenido y sus motores sin fuerza.</translation>
    </message>
    <message>
        <source>Emergency stop could not be confirmed: %1</source>
        <translation>No se pudo confirmar la parada de emergencia: %1</translation>
    </message>
    <message>
        <source>connecting…</source>
        <translation>conectando…</translation>
    </message>
    <message>
        <source>Emergency stop: no robot is connected.</source>
        <translation>Parada de emergencia: no hay ningún robot conectado.</translation>
    </message>
    <message>
        <source>EMERGENCY STOP sent.</source>
        <translation>PARADA DE EMERGENCIA enviada.</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Atajos de teclado</translation>
    </message>
    <message>
        <source>Diagnostics</source>
        <translation>Diagnóstico</translation>
    </message>
    <message>
        <source>GUI event loop: worst stall %1 ms (%2 ms of it the console&apos;s own work), mean lateness %3 ms over %4 samples; pauses of the whole computer: %5 (longest %6 ms).
Robot link: %7
Ollama: %8</source>
        <translation>Bucle de eventos de la interfaz: peor bloqueo %1 ms (%2 ms de trabajo propio de la consola), retraso medio %3 ms en %4 muestras; pausas de todo el equipo: %5 (la más larga %6 ms).
Enlace con el robot: %7
Ollama: %8</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <source>The report can be read but not edited: %1</source>
        <translation>El informe se puede leer pero no editar: %1</translation>
    </message>
    <message>
        <source>&amp;Walk-through with the laptop camera…</source>
        <translation>&amp;Recorrido con la cámara del portátil…</translation>
    </message>
    <message>
        <source>Choose the video file to import.</source>
        <translation>Elija el archivo de vídeo que quiere importar.</translation>
    </message>
    <message>
        <source>&lt;table&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Space&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Emergency stop (always)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+T&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Keyboard teleop on/off; then hold &lt;b&gt;Shift&lt;/b&gt; with W/S, A/D, Q/E&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Up / Ctrl+Down&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Stand up / lie down&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+K / Ctrl+Shift+K&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Connect / disconnect the robot&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+N / Ctrl+O&lt;/b&gt;&lt;/td&gt;&lt;td&gt;New / open inspection&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;F5 / F6 / Shift+F5&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Run / pause / stop the route&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+R&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Record a route while driving by teleop / stop recording&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;N, G, W&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Map: navigate, set goal, edit waypoints&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;T, F, R&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Map: top-down, follow robot, reset view&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Home&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Map: find the robot and follow it again&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Esc&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Leave review: back to the live camera&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+1 / Ctrl+2&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Drive layout / Review layout&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Arrows, +, −&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Map: orbit (Shift: pan), zoom; timeline: previous/next frame, zoom&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Shift+D / Ctrl+Shift+L&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Daylight theme / large controls&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Tab&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Move between panels&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;table&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Espacio&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Parada de emergencia (siempre)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+T&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Teleoperación con teclado sí/no; después mantenga &lt;b&gt;Mayús&lt;/b&gt; con W/S, A/D, Q/E&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Arriba / Ctrl+Abajo&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Levantarse / tumbarse&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+K / Ctrl+Mayús+K&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Conectar / desconectar el robot&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+N / Ctrl+O&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Nueva / abrir inspección&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;F5 / F6 / Mayús+F5&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Ejecutar / pausar / detener la ruta&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+R&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Grabar una ruta mientras conduce por teleoperación / detener la grabación&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;N, G, W&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Mapa: navegar, fijar objetivo, editar puntos de ruta&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;T, F, R&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Mapa: vista cenital, seguir al robot, restablecer vista&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Inicio&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Mapa: buscar el robot y volver a seguirlo&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Esc&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Salir de la revisión: volver a la cámara en vivo&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+1 / Ctrl+2&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Disposición de conducción / de revisión&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Flechas, +, −&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Mapa: orbitar (Mayús: desplazar), zoom; línea de tiempo: fotograma anterior/siguiente, zoom&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Mayús+D / Ctrl+Mayús+L&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Tema de luz diurna / controles grandes&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Tab&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Pasar de un panel a otro&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
    <message>
        <source>Simulated Go2 (%1)</source>
        <translation>Go2 simulado (%1)</translation>
    </message>
    <message>
        <source>&amp;Webhook…</source>
        <translation>&amp;Webhook…</translation>
    </message>
    <message>
        <source>Send this inspection&apos;s events (report ready, a finding&apos;s status changed) to a site office&apos;s system</source>
        <translation>Enviar los eventos de esta inspección (informe listo, cambio de estado de un hallazgo) al sistema de la oficina de obra</translation>
    </message>
    <message>
        <source>Open an inspection first: a webhook belongs to one inspection.</source>
        <translation>Abra primero una inspección: un webhook pertenece a una inspección.</translation>
    </message>
    <message>
        <source>The webhook cannot be set: %1</source>
        <translation>No se puede configurar el webhook: %1</translation>
    </message>
    <message>
        <source>Webhook saved. Events are sent while this inspection is open.</source>
        <translation>Webhook guardado. Los eventos se envían mientras esta inspección esté abierta.</translation>
    </message>
    <message>
        <source>&amp;Drive layout</source>
        <translation>Disposición de &amp;conducción</translation>
    </message>
    <message>
        <source>Camera and map large, for driving the robot (Ctrl+1)</source>
        <translation>Cámara y mapa grandes, para conducir el robot (Ctrl+1)</translation>
    </message>
    <message>
        <source>Re&amp;view layout</source>
        <translation>Disposición de re&amp;visión</translation>
    </message>
    <message>
        <source>Report and trace large, for reviewing the findings (Ctrl+2)</source>
        <translation>Informe y trazabilidad grandes, para revisar los hallazgos (Ctrl+2)</translation>
    </message>
    <message>
        <source>&amp;Back to live camera</source>
        <translation>&amp;Volver a la cámara en vivo</translation>
    </message>
    <message>
        <source>Leave review and show the live camera (Esc)</source>
        <translation>Salir de la revisión y mostrar la cámara en vivo (Esc)</translation>
    </message>
    <message>
        <source>Showing the live camera.</source>
        <translation>Se muestra la cámara en vivo.</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::MapView</name>
    <message>
        <source>&amp;Navigate</source>
        <translation>&amp;Navegar</translation>
    </message>
    <message>
        <source>Orbit, pan and zoom the view (N)</source>
        <translation>Orbitar, desplazar y ampliar la vista (N)</translation>
    </message>
    <message>
        <source>&amp;Goal</source>
        <translation>&amp;Objetivo</translation>
    </message>
    <message>
        <source>Click the floor to send the robot there; drag to set its heading (G)</source>
        <translation>Haga clic en el suelo para enviar allí al robot; arrastre para fijar su orientación (G)</translation>
    </message>
    <message>
        <source>&amp;Waypoints</source>
        <translation>&amp;Puntos de ruta</translation>
    </message>
    <message>
        <source>Click to add a waypoint, drag one to move it, Delete removes it (W)</source>
        <translation>Haga clic para añadir un punto de ruta, arrástrelo para moverlo, Supr lo elimina (W)</translation>
    </message>
    <message>
        <source>&amp;Top-down</source>
        <translation>Vista &amp;cenital</translation>
    </message>
    <message>
        <source>Look straight down on the map (T)</source>
        <translation>Mirar el mapa desde arriba (T)</translation>
    </message>
    <message>
        <source>&amp;Follow robot</source>
        <translation>&amp;Seguir al robot</translation>
    </message>
    <message>
        <source>Keep the robot in the centre of the view (F)</source>
        <translation>Mantener el robot en el centro de la vista (F)</translation>
    </message>
    <message>
        <source>&amp;Reset view</source>
        <translation>&amp;Restablecer vista</translation>
    </message>
    <message>
        <source>Show the whole map (R)</source>
        <translation>Mostrar todo el mapa (R)</translation>
    </message>
    <message>
        <source>&amp;Delete waypoint</source>
        <translation>&amp;Eliminar punto de ruta</translation>
    </message>
    <message>
        <source>&amp;Save route…</source>
        <translation>&amp;Guardar ruta…</translation>
    </message>
    <message>
        <source>&amp;Load route…</source>
        <translation>&amp;Cargar ruta…</translation>
    </message>
    <message>
        <source>Drag to orbit, right-drag or Shift+drag to pan, wheel to zoom; arrow keys work too</source>
        <translation>Arrastre para orbitar, arrastre con el botón derecho o con Mayús para desplazar, rueda para ampliar; las flechas también sirven</translation>
    </message>
    <message>
        <source>Goal set at (%1, %2) m, heading %3°</source>
        <translation>Objetivo fijado en (%1, %2) m, orientación %3°</translation>
    </message>
    <message>
        <source>Save route</source>
        <translation>Guardar ruta</translation>
    </message>
    <message>
        <source>SiteWalk routes (*.json)</source>
        <translation>Rutas de SiteWalk (*.json)</translation>
    </message>
    <message>
        <source>Route saved to %1</source>
        <translation>Ruta guardada en %1</translation>
    </message>
    <message>
        <source>Load route</source>
        <translation>Cargar ruta</translation>
    </message>
    <message numerus="yes">
        <source>Loaded %n waypoint(s)</source>
        <translation>
            <numerusform>Cargado %n punto de ruta</numerusform>
            <numerusform>Cargados %n puntos de ruta</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Voxels</source>
        <translation>&amp;Vóxeles</translation>
    </message>
    <message>
        <source>Show the OctoMap voxels on or off (V)</source>
        <translation>Mostrar u ocultar los vóxeles de OctoMap (V)</translation>
    </message>
    <message>
        <source>Showing %1 of %2 voxels (thinned evenly to keep the view fast).</source>
        <translation>Se muestran %1 de %2 vóxeles (aclarados de forma uniforme para que la vista siga siendo rápida).</translation>
    </message>
    <message>
        <source>Voxels made from the point map (%1 m cubes): no saved OctoMap here.</source>
        <translation>Vóxeles hechos a partir del mapa de puntos (cubos de %1 m): aquí no hay ningún OctoMap guardado.</translation>
    </message>
    <message>
        <source>Navigate</source>
        <comment>map tool</comment>
        <translation>Navegar</translation>
    </message>
    <message>
        <source>Goal</source>
        <comment>map tool</comment>
        <translation>Objetivo</translation>
    </message>
    <message>
        <source>Waypoints</source>
        <comment>map tool</comment>
        <translation>Puntos</translation>
    </message>
    <message>
        <source>Top-down</source>
        <comment>map tool</comment>
        <translation>Cenital</translation>
    </message>
    <message>
        <source>Follow</source>
        <comment>map tool</comment>
        <translation>Seguir</translation>
    </message>
    <message>
        <source>Reset</source>
        <comment>map tool: reset the view</comment>
        <translation>Vista</translation>
    </message>
    <message>
        <source>Voxels</source>
        <comment>map tool</comment>
        <translation>Vóxeles</translation>
    </message>
    <message>
        <source>Delete waypoint</source>
        <comment>map tool</comment>
        <translation>Borrar punto</translation>
    </message>
    <message>
        <source>Save route</source>
        <comment>map tool</comment>
        <translation>Guardar ruta</translation>
    </message>
    <message>
        <source>Load route</source>
        <comment>map tool</comment>
        <translation>Cargar ruta</translation>
    </message>
    <message>
        <source>Find &amp;robot</source>
        <translation>Buscar el &amp;robot</translation>
    </message>
    <message>
        <source>Centre the view on the robot and follow it again (Home)</source>
        <translation>Centrar la vista en el robot y volver a seguirlo (Inicio)</translation>
    </message>
    <message>
        <source>Find robot</source>
        <comment>map tool</comment>
        <translation>Buscar robot</translation>
    </message>
    <message>
        <source>No robot position yet: connect a robot or open an inspection with poses.</source>
        <translation>Todavía no hay posición del robot: conecte un robot o abra una inspección con posiciones.</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::MediaSources</name>
    <message numerus="yes">
        <source>Importing %1: %n frame(s)</source>
        <translation>
            <numerusform>Importando %1: %n fotograma</numerusform>
            <numerusform>Importando %1: %n fotogramas</numerusform>
        </translation>
    </message>
    <message>
        <source>Walk-through started: frames are stored in %1</source>
        <translation>Recorrido iniciado: los fotogramas se guardan en %1</translation>
    </message>
    <message numerus="yes">
        <source>Walk-through: %n frame(s) stored</source>
        <translation>
            <numerusform>Recorrido: %n fotograma guardado</numerusform>
            <numerusform>Recorrido: %n fotogramas guardados</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Walk-through ended: %n frame(s) stored.</source>
        <translation>
            <numerusform>Recorrido terminado: %n fotograma guardado.</numerusform>
            <numerusform>Recorrido terminado: %n fotogramas guardados.</numerusform>
        </translation>
    </message>
    <message>
        <source>SiteWalk</source>
        <translation>SiteWalk</translation>
    </message>
    <message>
        <source>Another import or walk-through is running: stop it first.</source>
        <translation>Ya hay una importación o un recorrido en curso: deténgalo primero.</translation>
    </message>
    <message>
        <source>Importing %1…</source>
        <translation>Importando %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message numerus="yes">
        <source>Imported %n frame(s) from the video.</source>
        <translation>
            <numerusform>Se importó %n fotograma del vídeo.</numerusform>
            <numerusform>Se importaron %n fotogramas del vídeo.</numerusform>
        </translation>
    </message>
    <message>
        <source>Walk-through: starting the camera…</source>
        <translation>Recorrido: iniciando la cámara…</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Detener</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::MissionControl</name>
    <message>
        <source>The report is written: its findings are in the Report panel.</source>
        <translation>El informe está escrito: sus hallazgos están en el panel Informe.</translation>
    </message>
    <message numerus="yes">
        <source>The scene&apos;s inspection route is loaded (%n waypoint(s)); press Run route (F5).</source>
        <translation>
            <numerusform>La ruta de inspección de la escena está cargada (%n punto de paso); pulse Ejecutar ruta (F5).</numerusform>
            <numerusform>La ruta de inspección de la escena está cargada (%n puntos de paso); pulse Ejecutar ruta (F5).</numerusform>
        </translation>
    </message>
    <message>
        <source>Connect a robot first (Robot ▸ Connect), then run the route.</source>
        <translation>Conecte primero un robot (Robot ▸ Conectar) y luego ejecute la ruta.</translation>
    </message>
    <message>
        <source>The route has no waypoints: add some on the map with the Waypoints tool (W).</source>
        <translation>La ruta no tiene puntos de paso: añada algunos en el mapa con la herramienta Puntos de paso (W).</translation>
    </message>
    <message>
        <source>The robot is not standing (emergency stop or lying down): stand it up (Ctrl+Up), then run the route again.</source>
        <translation>El robot no está de pie (parada de emergencia o tumbado): levántelo (Ctrl+Arriba) y vuelva a ejecutar la ruta.</translation>
    </message>
    <message>
        <source>The robot is not standing: stand it up (Ctrl+Up) before sending it to a goal.</source>
        <translation>El robot no está de pie: levántelo (Ctrl+Arriba) antes de enviarlo a un destino.</translation>
    </message>
    <message>
        <source>Analysing the waiting frames again…</source>
        <translation>Analizando de nuevo los fotogramas en espera…</translation>
    </message>
    <message>
        <source>Going to the goal.</source>
        <translation>Yendo al destino.</translation>
    </message>
    <message>
        <source>Route started.</source>
        <translation>Ruta iniciada.</translation>
    </message>
    <message>
        <source>On the way to the goal.</source>
        <translation>En camino al destino.</translation>
    </message>
    <message>
        <source>On the way to waypoint %1 of %2.</source>
        <translation>En camino al punto de paso %1 de %2.</translation>
    </message>
    <message>
        <source>Reached waypoint %1 of %2.</source>
        <translation>Punto de paso %1 de %2 alcanzado.</translation>
    </message>
    <message>
        <source>The way to waypoint %1 is blocked; trying to get free (%2).</source>
        <translation>El camino al punto de paso %1 está bloqueado; intentando liberarse (%2).</translation>
    </message>
    <message>
        <source>Localization lost: the robot stopped and waits for SLAM to find its place.</source>
        <translation>Localización perdida: el robot se detuvo y espera a que el SLAM encuentre su posición.</translation>
    </message>
    <message>
        <source>Localization is back; the route goes on.</source>
        <translation>La localización ha vuelto; la ruta continúa.</translation>
    </message>
    <message>
        <source>Route paused. Resume (F6) goes on from here.</source>
        <translation>Ruta en pausa. Reanudar (F6) continúa desde aquí.</translation>
    </message>
    <message>
        <source>Route resumed.</source>
        <translation>Ruta reanudada.</translation>
    </message>
    <message numerus="yes">
        <source>Route completed %n time(s); walking it again.</source>
        <translation>
            <numerusform>Ruta completada %n vez; recorriéndola de nuevo.</numerusform>
            <numerusform>Ruta completada %n veces; recorriéndola de nuevo.</numerusform>
        </translation>
    </message>
    <message>
        <source>Goal reached.</source>
        <translation>Destino alcanzado.</translation>
    </message>
    <message>
        <source>Route complete: every waypoint reached.</source>
        <translation>Ruta completa: todos los puntos de paso alcanzados.</translation>
    </message>
    <message>
        <source>The mission failed: %1</source>
        <translation>La misión falló: %1</translation>
    </message>
    <message>
        <source>Route stopped.</source>
        <translation>Ruta detenida.</translation>
    </message>
    <message>
        <source>&amp;Resume route</source>
        <translation>&amp;Reanudar ruta</translation>
    </message>
    <message>
        <source>&amp;Pause route</source>
        <translation>&amp;Pausar ruta</translation>
    </message>
    <message>
        <source>Retry &amp;analysis of waiting frames</source>
        <translation>Reintentar &amp;análisis de los fotogramas en espera</translation>
    </message>
    <message>
        <source>A route is being recorded: stop the recording (Ctrl+R) before running it.</source>
        <translation>Se está grabando una ruta: detenga la grabación (Ctrl+R) antes de ejecutarla.</translation>
    </message>
    <message>
        <source>Recording waits for SLAM to place the robot on the map; keep it still a moment.</source>
        <translation>La grabación espera a que el SLAM sitúe al robot en el mapa; manténgalo quieto un momento.</translation>
    </message>
    <message numerus="yes">
        <source>Recording the route: %n waypoint(s) so far. Press Stop recording (Ctrl+R) when done.</source>
        <translation>
            <numerusform>Grabando la ruta: %n punto de ruta hasta ahora. Pulse Detener grabación (Ctrl+R) al terminar.</numerusform>
            <numerusform>Grabando la ruta: %n puntos de ruta hasta ahora. Pulse Detener grabación (Ctrl+R) al terminar.</numerusform>
        </translation>
    </message>
    <message>
        <source>Connect a robot first (Robot ▸ Connect), then record the route while you drive it.</source>
        <translation>Conecte primero un robot (Robot ▸ Conectar) y después grabe la ruta mientras lo conduce.</translation>
    </message>
    <message>
        <source>A route is running: stop it (Shift+F5) before recording a new one.</source>
        <translation>Hay una ruta en marcha: deténgala (Mayús+F5) antes de grabar otra.</translation>
    </message>
    <message numerus="yes">
        <source>Recording makes a new route. Replace the %n waypoint(s) of the current route? (Save it first with Save route… to keep it.)</source>
        <translation>
            <numerusform>Grabar crea una ruta nueva. ¿Sustituir el %n punto de ruta de la ruta actual? (Guárdela antes con Guardar ruta… para conservarla.)</numerusform>
            <numerusform>Grabar crea una ruta nueva. ¿Sustituir los %n puntos de ruta de la ruta actual? (Guárdela antes con Guardar ruta… para conservarla.)</numerusform>
        </translation>
    </message>
    <message>
        <source>Record a new route</source>
        <translation>Grabar una ruta nueva</translation>
    </message>
    <message>
        <source>Recording the route: drive the robot with keyboard teleop (Ctrl+T, then hold Shift with W/A/S/D, Q/E). A waypoint is added every %1 m and at each turn. Press Stop recording (Ctrl+R) when done.</source>
        <translation>Grabando la ruta: conduzca el robot con la teleoperación por teclado (Ctrl+T y luego mantenga Mayús con W/A/S/D, Q/E). Se añade un punto de ruta cada %1 m y en cada giro. Pulse Detener grabación (Ctrl+R) al terminar.</translation>
    </message>
    <message>
        <source>Recording stopped: no waypoint was recorded (the robot&apos;s position was not known yet).</source>
        <translation>Grabación detenida: no se grabó ningún punto de ruta (aún no se conocía la posición del robot).</translation>
    </message>
    <message numerus="yes">
        <source>Route recorded: %n waypoint(s). Move them on the map or edit the table, save the route (Save route…) or run it (F5).</source>
        <translation>
            <numerusform>Ruta grabada: %n punto de ruta. Muévalo en el mapa o edite la tabla, guarde la ruta (Guardar ruta…) o ejecútela (F5).</numerusform>
            <numerusform>Ruta grabada: %n puntos de ruta. Muévalos en el mapa o edite la tabla, guarde la ruta (Guardar ruta…) o ejecútela (F5).</numerusform>
        </translation>
    </message>
    <message>
        <source>Stop rec&amp;ording</source>
        <translation>Detener la gra&amp;bación</translation>
    </message>
    <message>
        <source>Rec&amp;ord route</source>
        <translation>Gra&amp;bar ruta</translation>
    </message>
    <message>
        <source>Drive the robot by keyboard teleop (Ctrl+T) and a waypoint is recorded every few metres; press again to stop. Key: Ctrl+R</source>
        <translation>Conduzca el robot con la teleoperación por teclado (Ctrl+T) y se graba un punto de ruta cada pocos metros; pulse de nuevo para detener. Tecla: Ctrl+R</translation>
    </message>
    <message>
        <source>Preparing hybrid retrieval: the regulations are embedded with %1, once (later analyses reuse them); the frames wait meanwhile.</source>
        <translation>Preparando la búsqueda híbrida: se calculan los embeddings de las normas con %1, una sola vez (los análisis siguientes los reutilizan); mientras tanto los fotogramas esperan.</translation>
    </message>
    <message>
        <source>Embedding regulations…</source>
        <translation>Preparando normas…</translation>
    </message>
    <message>
        <source>Embedding regulations %v/%m</source>
        <translation>Preparando normas %v/%m</translation>
    </message>
    <message>
        <source>Hybrid retrieval is ready: the regulations were embedded in %1 s.</source>
        <translation>La búsqueda híbrida está lista: los embeddings de las normas se calcularon en %1 s.</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::MissionPanel</name>
    <message>
        <source>x (m)</source>
        <translation>x (m)</translation>
    </message>
    <message>
        <source>y (m)</source>
        <translation>y (m)</translation>
    </message>
    <message>
        <source>heading (°)</source>
        <translation>orientación (°)</translation>
    </message>
    <message>
        <source>&amp;Run route</source>
        <translation>&amp;Ejecutar ruta</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pausar</translation>
    </message>
    <message>
        <source>S&amp;top route</source>
        <translation>&amp;Detener ruta</translation>
    </message>
    <message>
        <source>&amp;Delete</source>
        <translation>&amp;Eliminar</translation>
    </message>
    <message>
        <source>Res&amp;ume</source>
        <translation>Rea&amp;nudar</translation>
    </message>
    <message>
        <source>Re&amp;peat the route until stopped</source>
        <translation>Re&amp;petir la ruta hasta detenerla</translation>
    </message>
    <message>
        <source>Walk the route again and again (a patrol) until you stop it</source>
        <translation>Recorrer la ruta una y otra vez (una ronda) hasta que la detenga</translation>
    </message>
    <message numerus="yes">
        <source>Retry analysis (%n frame(s))</source>
        <translation>
            <numerusform>Reintentar análisis (%n fotograma)</numerusform>
            <numerusform>Reintentar análisis (%n fotogramas)</numerusform>
        </translation>
    </message>
    <message>
        <source>Send the frames that wait or failed to the AI stages again</source>
        <translation>Enviar de nuevo a las etapas de IA los fotogramas en espera o fallidos</translation>
    </message>
    <message>
        <source>Stop recording</source>
        <translation>Detener grabación</translation>
    </message>
    <message>
        <source>Record route</source>
        <translation>Grabar ruta</translation>
    </message>
    <message>
        <source>Drive the robot with keyboard teleop (Ctrl+T) and a waypoint is added every few metres and at each turn; press again to stop. Shortcut: Ctrl+R</source>
        <translation>Conduzca el robot con la teleoperación por teclado (Ctrl+T) y se añade un punto de ruta cada pocos metros y en cada giro; pulse de nuevo para detener. Atajo: Ctrl+R</translation>
    </message>
    <message>
        <source>a waypoint every</source>
        <translation>un punto de ruta cada</translation>
    </message>
    <message>
        <source> m</source>
        <comment>metres</comment>
        <translation> m</translation>
    </message>
    <message>
        <source>Distance the robot walks between two recorded waypoints</source>
        <translation>Distancia que camina el robot entre dos puntos de ruta grabados</translation>
    </message>
    <message>
        <source>Add waypoints on the map (Waypoints tool) or record them while driving (Record route), then run the route.</source>
        <translation>Añada puntos de ruta en el mapa (herramienta Puntos de ruta) o grábelos mientras conduce (Grabar ruta) y después ejecute la ruta.</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::OllamaProbe</name>
    <message>
        <source>The server&apos;s model list is far too large: is it Ollama?</source>
        <translation>La lista de modelos del servidor es demasiado grande: ¿es Ollama?</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::ReviewPanel</name>
    <message>
        <source>Exported to %1</source>
        <translation>Exportado a %1</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Deshacer</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Rehacer</translation>
    </message>
    <message>
        <source>Add from frame</source>
        <translation>Añadir del fotograma</translation>
    </message>
    <message>
        <source>Add a finding of your own from the frame chosen below</source>
        <translation>Añadir un hallazgo propio a partir del fotograma elegido abajo</translation>
    </message>
    <message>
        <source>Merge</source>
        <translation>Combinar</translation>
    </message>
    <message>
        <source>Merge the selected findings into the first one</source>
        <translation>Combinar los hallazgos seleccionados en el primero</translation>
    </message>
    <message>
        <source>Split</source>
        <translation>Dividir</translation>
    </message>
    <message>
        <source>Split the selected finding into one finding per frame</source>
        <translation>Dividir el hallazgo seleccionado en un hallazgo por fotograma</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
    <message>
        <source>PDF report...</source>
        <translation>Informe PDF...</translation>
    </message>
    <message>
        <source>HTML page...</source>
        <translation>Página HTML...</translation>
    </message>
    <message>
        <source>Markdown...</source>
        <translation>Markdown...</translation>
    </message>
    <message>
        <source>CSV checklist...</source>
        <translation>Lista de verificación CSV...</translation>
    </message>
    <message>
        <source>JSON trace...</source>
        <translation>Trazabilidad JSON...</translation>
    </message>
    <message>
        <source>BCF issues for BIM tools...</source>
        <translation>Incidencias BCF para herramientas BIM...</translation>
    </message>
    <message>
        <source>MCAP recording for Foxglove...</source>
        <translation>Grabación MCAP para Foxglove...</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportar</translation>
    </message>
    <message>
        <source>Entry</source>
        <translation>Entrada</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>Gravedad</translation>
    </message>
    <message>
        <source>Category</source>
        <translation>Categoría</translation>
    </message>
    <message>
        <source>Title</source>
        <translation>Título</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>Fotogramas</translation>
    </message>
    <message>
        <source>Frame verdict</source>
        <translation>Veredicto del fotograma</translation>
    </message>
    <message>
        <source>Frame </source>
        <translation>Fotograma </translation>
    </message>
    <message>
        <source>really safe</source>
        <translation>realmente seguro</translation>
    </message>
    <message>
        <source>really unsafe</source>
        <translation>realmente inseguro</translation>
    </message>
    <message>
        <source>Why (kept beside the model&apos;s verdict)</source>
        <translation>Por qué (se guarda junto al veredicto del modelo)</translation>
    </message>
    <message>
        <source>Override</source>
        <translation>Corregir</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Borrar</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Open an inspection to review its findings.</source>
        <translation>Abra una inspección para revisar sus hallazgos.</translation>
    </message>
    <message>
        <source>Every change is saved at once. Reviewing as %1.</source>
        <translation>Cada cambio se guarda al instante. Revisando como %1.</translation>
    </message>
    <message>
        <source>The inspector&apos;s: kept when the report is regenerated</source>
        <translation>Del inspector: se conserva al regenerar el informe</translation>
    </message>
    <message>
        <source>The model&apos;s draft</source>
        <translation>Borrador del modelo</translation>
    </message>
    <message>
        <source>model: %1 (%2)</source>
        <translation>modelo: %1 (%2)</translation>
    </message>
    <message>
        <source>model: not assessed</source>
        <translation>modelo: sin evaluar</translation>
    </message>
    <message>
        <source>Undo: %1</source>
        <translation>Deshacer: %1</translation>
    </message>
    <message>
        <source>Redo: %1</source>
        <translation>Rehacer: %1</translation>
    </message>
    <message>
        <source>New finding</source>
        <translation>Nuevo hallazgo</translation>
    </message>
    <message>
        <source>Only a finding with two or more frames can be split.</source>
        <translation>Solo se puede dividir un hallazgo con dos o más fotogramas.</translation>
    </message>
    <message>
        <source>Export the inspection</source>
        <translation>Exportar la inspección</translation>
    </message>
    <message>
        <source>Exporting to %1...</source>
        <translation>Exportando a %1...</translation>
    </message>
    <message>
        <source>PDF report (*.pdf)</source>
        <translation>Informe PDF (*.pdf)</translation>
    </message>
    <message>
        <source>HTML page (*.html)</source>
        <translation>Página HTML (*.html)</translation>
    </message>
    <message>
        <source>Markdown (*.md)</source>
        <translation>Markdown (*.md)</translation>
    </message>
    <message>
        <source>JSON trace (*.json)</source>
        <translation>Traza JSON (*.json)</translation>
    </message>
    <message>
        <source>CSV checklist (*.csv)</source>
        <translation>Lista de comprobación CSV (*.csv)</translation>
    </message>
    <message>
        <source>BCF issues for BIM tools (*.bcfzip)</source>
        <translation>Incidencias BCF para herramientas BIM (*.bcfzip)</translation>
    </message>
    <message>
        <source>MCAP recording for Foxglove (*.mcap)</source>
        <translation>Grabación MCAP para Foxglove (*.mcap)</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::RobotPanel</name>
    <message>
        <source>Link</source>
        <translation>Enlace</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modo</translation>
    </message>
    <message>
        <source>Battery</source>
        <translation>Batería</translation>
    </message>
    <message>
        <source>Latency</source>
        <translation>Latencia</translation>
    </message>
    <message>
        <source>Stand &amp;up</source>
        <translation>&amp;Levantarse</translation>
    </message>
    <message>
        <source>&amp;Lie down</source>
        <translation>&amp;Tumbarse</translation>
    </message>
    <message>
        <source>Speed limit: %1 m/s</source>
        <translation>Límite de velocidad: %1 m/s</translation>
    </message>
    <message>
        <source>Speed limit</source>
        <translation>Límite de velocidad</translation>
    </message>
    <message>
        <source>&amp;Keyboard teleop</source>
        <translation>&amp;Teleoperación con teclado</translation>
    </message>
    <message>
        <source>Off. Turn on to drive with the keyboard.</source>
        <translation>Desactivada. Actívela para conducir con el teclado.</translation>
    </message>
    <message>
        <source>Moving: release Shift to stop.</source>
        <translation>En movimiento: suelte Mayús para parar.</translation>
    </message>
    <message>
        <source>Hold Shift (dead-man) with W/S forward/back, A/D sideways, Q/E turn.</source>
        <translation>Mantenga Mayús (hombre muerto) con W/S adelante/atrás, A/D lateral, Q/E girar.</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>sin conexión</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>desconocido</translation>
    </message>
    <message>
        <source>idle</source>
        <comment>robot mode</comment>
        <translation>en reposo</translation>
    </message>
    <message>
        <source>balance stand</source>
        <comment>robot mode</comment>
        <translation>de pie (equilibrio)</translation>
    </message>
    <message>
        <source>walking</source>
        <comment>robot mode</comment>
        <translation>caminando</translation>
    </message>
    <message>
        <source>lying down</source>
        <comment>robot mode</comment>
        <translation>tumbado</translation>
    </message>
    <message>
        <source>damped (emergency stop)</source>
        <comment>robot mode</comment>
        <translation>amortiguado (parada de emergencia)</translation>
    </message>
    <message>
        <source>recovery stand</source>
        <comment>robot mode</comment>
        <translation>levantándose (recuperación)</translation>
    </message>
    <message>
        <source>disconnected</source>
        <comment>robot link</comment>
        <translation>desconectado</translation>
    </message>
    <message>
        <source>connecting</source>
        <comment>robot link</comment>
        <translation>conectando</translation>
    </message>
    <message>
        <source>ok</source>
        <comment>robot link</comment>
        <translation>bien</translation>
    </message>
    <message>
        <source>degraded</source>
        <comment>robot link</comment>
        <translation>degradado</translation>
    </message>
    <message>
        <source>lost</source>
        <comment>robot link</comment>
        <translation>perdido</translation>
    </message>
    <message>
        <source>%1 % (%2 V)</source>
        <translation>%1 % (%2 V)</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::SavedMap</name>
    <message>
        <source>The saved map %1 cannot be read (%2); the findings are shown without it.</source>
        <translation>No se puede leer el mapa guardado %1 (%2); los hallazgos se muestran sin él.</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::SettingsDialog</name>
    <message>
        <source>How long any later request may wait for its first words before it is tried again</source>
        <translation>Cuánto puede esperar cualquier petición posterior sus primeras palabras antes de reintentarla</translation>
    </message>
    <message>
        <source>How long a model&apos;s first request may wait for its first words while the server loads the model (a large model on a laptop GPU can take minutes)</source>
        <translation>Cuánto puede esperar la primera petición a un modelo sus primeras palabras mientras el servidor carga el modelo (un modelo grande en la GPU de un portátil puede tardar minutos)</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Wait for an &amp;answer to start:</source>
        <translation>Espera al &amp;inicio de la respuesta:</translation>
    </message>
    <message>
        <source>Wait for a mo&amp;del to load:</source>
        <translation>Espera a que cargue el mo&amp;delo:</translation>
    </message>
    <message>
        <source>The system&apos;s (%1)</source>
        <translation>El del sistema (%1)</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Configuración</translation>
    </message>
    <message>
        <source>&amp;Check</source>
        <translation>&amp;Comprobar</translation>
    </message>
    <message>
        <source>Ask the server which models are installed</source>
        <translation>Preguntar al servidor qué modelos están instalados</translation>
    </message>
    <message>
        <source>Ollama &amp;endpoint:</source>
        <translation>&amp;Dirección de Ollama:</translation>
    </message>
    <message>
        <source>B1 &amp;caption model:</source>
        <translation>Modelo de &amp;descripción B1:</translation>
    </message>
    <message>
        <source>B2 &amp;rules model:</source>
        <translation>Modelo de &amp;reglas B2:</translation>
    </message>
    <message>
        <source>B3 &amp;assessment model:</source>
        <translation>Modelo de &amp;evaluación B3:</translation>
    </message>
    <message>
        <source>B4 re&amp;port model:</source>
        <translation>Modelo de &amp;informe B4:</translation>
    </message>
    <message>
        <source>Analysis &amp;frame rate (per s):</source>
        <translation>&amp;Fotogramas analizados (por s):</translation>
    </message>
    <message>
        <source>Falls</source>
        <translation>Caídas</translation>
    </message>
    <message>
        <source>Housekeeping</source>
        <translation>Orden y limpieza</translation>
    </message>
    <message>
        <source>PPE</source>
        <translation>EPI</translation>
    </message>
    <message>
        <source>Electrical</source>
        <translation>Eléctrico</translation>
    </message>
    <message>
        <source>Struck-by</source>
        <translation>Golpes</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>Otros</translation>
    </message>
    <message>
        <source>Unsafe from severity (%1):</source>
        <translation>Inseguro desde la gravedad (%1):</translation>
    </message>
    <message>
        <source>Re&amp;trieval:</source>
        <translation>&amp;Búsqueda:</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Idioma:</translation>
    </message>
    <message>
        <source>T&amp;heme:</source>
        <translation>&amp;Tema:</translation>
    </message>
    <message>
        <source>Keywords (BM25)</source>
        <translation>Palabras clave (BM25)</translation>
    </message>
    <message>
        <source>Hybrid (keywords + embeddings)</source>
        <translation>Híbrida (palabras clave + embeddings)</translation>
    </message>
    <message>
        <source>Normal</source>
        <translation>Normal</translation>
    </message>
    <message>
        <source>Daylight (high contrast)</source>
        <translation>Luz diurna (alto contraste)</translation>
    </message>
    <message>
        <source>&amp;Large touch-friendly controls</source>
        <translation>Controles &amp;grandes para pantalla táctil</translation>
    </message>
    <message>
        <source>Frames of this category at or above this severity count as unsafe</source>
        <translation>Los fotogramas de esta categoría con esta gravedad o mayor cuentan como inseguros</translation>
    </message>
    <message>
        <source>No installed models found: is Ollama running at this address?</source>
        <translation>No se encontraron modelos instalados: ¿está Ollama en marcha en esta dirección?</translation>
    </message>
    <message numerus="yes">
        <source>%n model(s) installed on the server.</source>
        <translation>
            <numerusform>%n modelo instalado en el servidor.</numerusform>
            <numerusform>%n modelos instalados en el servidor.</numerusform>
        </translation>
    </message>
    <message>
        <source>E&amp;mbedding model:</source>
        <translation>Modelo de e&amp;mbeddings:</translation>
    </message>
    <message>
        <source>The model hybrid retrieval embeds the regulations and each caption with (install it with ollama pull)</source>
        <translation>El modelo con el que la búsqueda híbrida calcula los embeddings de las normas y de cada descripción (instálelo con ollama pull)</translation>
    </message>
    <message>
        <source>%1 is another machine reached over plain HTTP: camera frames and site descriptions will leave this machine unencrypted. Use http://127.0.0.1:11434 or an HTTPS endpoint you trust.</source>
        <translation>%1 es otra máquina a la que se llega por HTTP sin cifrar: las imágenes de la cámara y las descripciones de la obra saldrán de esta máquina sin cifrar. Use http://127.0.0.1:11434 o una dirección HTTPS de confianza.</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::StartDialog</name>
    <message>
        <source>Start an inspection</source>
        <translation>Iniciar una inspección</translation>
    </message>
    <message>
        <source>Where do you want to inspect?</source>
        <translation>¿Dónde quiere inspeccionar?</translation>
    </message>
    <message>
        <source>&amp;Simulated site (no robot needed)</source>
        <translation>Obra &amp;simulada (no hace falta robot)</translation>
    </message>
    <message>
        <source>Unitree &amp;Go2 on the network</source>
        <translation>Unitree &amp;Go2 en la red</translation>
    </message>
    <message>
        <source>Open a &amp;past inspection</source>
        <translation>Abrir una inspección &amp;anterior</translation>
    </message>
    <message>
        <source>Import a &amp;video</source>
        <translation>Importar un &amp;vídeo</translation>
    </message>
    <message>
        <source>&amp;Camera on this computer (walk-through on foot)</source>
        <translation>&amp;Cámara de este ordenador (recorrido a pie)</translation>
    </message>
    <message>
        <source>&amp;Camera on this computer (none found)</source>
        <translation>&amp;Cámara de este ordenador (no se encontró ninguna)</translation>
    </message>
    <message>
        <source>Sc&amp;ene:</source>
        <translation>&amp;Escena:</translation>
    </message>
    <message>
        <source>Network &amp;interface:</source>
        <translation>&amp;Interfaz de red:</translation>
    </message>
    <message>
        <source>DDS &amp;domain id:</source>
        <translation>Id. de &amp;dominio DDS:</translation>
    </message>
    <message>
        <source>&amp;LiDAR topic:</source>
        <translation>&amp;Tema del LiDAR:</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>&amp;Examinar…</translation>
    </message>
    <message>
        <source>Inspection &amp;folder:</source>
        <translation>&amp;Carpeta de la inspección:</translation>
    </message>
    <message>
        <source>Video &amp;file:</source>
        <translation>&amp;Archivo de vídeo:</translation>
    </message>
    <message>
        <source>Open an inspection folder</source>
        <translation>Abrir una carpeta de inspección</translation>
    </message>
    <message>
        <source>Import a video</source>
        <translation>Importar un vídeo</translation>
    </message>
    <message>
        <source>Videos (*.mp4 *.mov *.avi *.mkv);;All files (*)</source>
        <translation>Vídeos (*.mp4 *.mov *.avi *.mkv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Frames from the default camera are stored at the analysis frame rate as you walk, and analysed like the robot&apos;s.</source>
        <translation>Los fotogramas de la cámara predeterminada se guardan a la frecuencia de análisis mientras camina, y se analizan como los del robot.</translation>
    </message>
    <message>
        <source>No camera found: plug one in or choose another source</source>
        <translation>No se encontró ninguna cámara: conecte una o elija otra fuente</translation>
    </message>
    <message>
        <source>Scene A: ladder beside a forklift, bricks, no PPE, cords in water</source>
        <translation>Escena A: escalera junto a una carretilla elevadora, ladrillos, sin EPI, cables en el agua</translation>
    </message>
    <message>
        <source>Scene B: ladder on a machine, no hard hat, bricks, raised load, cords in water</source>
        <translation>Escena B: escalera sobre una máquina, sin casco, ladrillos, carga elevada, cables en el agua</translation>
    </message>
    <message>
        <source>Scene C: work atop a machine, person on a lift table, raised load, cords in water</source>
        <translation>Escena C: trabajo encima de una máquina, persona en una mesa elevadora, carga elevada, cables en el agua</translation>
    </message>
    <message>
        <source>Corridor (University of Freiburg building 079): out and back, closing a loop</source>
        <translation>Pasillo (edificio 079 de la Universidad de Friburgo): ida y vuelta, cerrando un bucle</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::StatusIndicators</name>
    <message>
        <source>Robot: %1</source>
        <translation>Robot: %1</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <source>Battery: –</source>
        <translation>Batería: –</translation>
    </message>
    <message>
        <source>Battery: %1 %</source>
        <translation>Batería: %1 %</translation>
    </message>
    <message>
        <source>Localization: %1</source>
        <translation>Localización: %1</translation>
    </message>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>Ollama: %1</source>
        <translation>Ollama: %1</translation>
    </message>
    <message>
        <source>not checked</source>
        <translation>sin comprobar</translation>
    </message>
    <message>
        <source>Analysis %v/%m</source>
        <translation>Análisis %v/%m</translation>
    </message>
    <message>
        <source>unencrypted</source>
        <translation>sin cifrar</translation>
    </message>
    <message>
        <source>Webhook: %1 sent, %2 waiting</source>
        <translation>Webhook: %1 enviados, %2 en espera</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::ToolbarLabels</name>
    <message>
        <source>New</source>
        <comment>toolbar: new inspection</comment>
        <translation>Nueva</translation>
    </message>
    <message>
        <source>Open</source>
        <comment>toolbar: open inspection</comment>
        <translation>Abrir</translation>
    </message>
    <message>
        <source>Video</source>
        <comment>toolbar: import a video</comment>
        <translation>Vídeo</translation>
    </message>
    <message>
        <source>Camera</source>
        <comment>toolbar: walk-through with the laptop camera</comment>
        <translation>Cámara</translation>
    </message>
    <message>
        <source>Run</source>
        <comment>toolbar: run the route</comment>
        <translation>Ejecutar</translation>
    </message>
    <message>
        <source>Pause</source>
        <comment>toolbar: pause the route</comment>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>End route</source>
        <comment>toolbar: stop the route (not the emergency stop)</comment>
        <translation>Fin ruta</translation>
    </message>
    <message>
        <source>Stand</source>
        <comment>toolbar: stand up</comment>
        <translation>De pie</translation>
    </message>
    <message>
        <source>Lie down</source>
        <comment>toolbar: lie down</comment>
        <translation>Tumbar</translation>
    </message>
    <message>
        <source>Teleop</source>
        <comment>toolbar: keyboard teleoperation</comment>
        <translation>Teleop.</translation>
    </message>
    <message>
        <source>Daylight</source>
        <comment>toolbar: daylight theme</comment>
        <translation>Luz día</translation>
    </message>
    <message>
        <source>Drive</source>
        <comment>toolbar: the Drive layout (camera and map large)</comment>
        <translation>Conducir</translation>
    </message>
    <message>
        <source>Review</source>
        <comment>toolbar: the Review layout (report and trace large)</comment>
        <translation>Revisar</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::TracePanel</name>
    <message>
        <source>Step</source>
        <translation>Paso</translation>
    </message>
    <message>
        <source>What it says</source>
        <translation>Qué dice</translation>
    </message>
    <message>
        <source>Select a report line, a finding or a frame to see where it came from.</source>
        <translation>Seleccione una línea del informe, un hallazgo o un fotograma para ver de dónde procede.</translation>
    </message>
    <message>
        <source>no pose recorded</source>
        <translation>sin posición registrada</translation>
    </message>
    <message>
        <source>map position (%1, %2) m</source>
        <translation>posición en el mapa (%1, %2) m</translation>
    </message>
    <message>
        <source>Frame %1 at %2 s, %3</source>
        <translation>Fotograma %1 a los %2 s, %3</translation>
    </message>
    <message>
        <source>Override</source>
        <translation>Corrección</translation>
    </message>
    <message>
        <source>%1 by %2: %3</source>
        <translation>%1 por %2: %3</translation>
    </message>
    <message>
        <source>&lt;p&gt;A person set this frame to &lt;b&gt;%1&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;%2&lt;/p&gt;</source>
        <translation>&lt;p&gt;Una persona marcó este fotograma como &lt;b&gt;%1&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;%2&lt;/p&gt;</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>fallido: %1</translation>
    </message>
    <message>
        <source>%1, severity %2: %3</source>
        <translation>%1, gravedad %2: %3</translation>
    </message>
    <message>
        <source>&lt;h3&gt;%1 Safety assessment&lt;/h3&gt;&lt;p&gt;&lt;b&gt;%2&lt;/b&gt;, severity %3 of 5&lt;/p&gt;&lt;p&gt;%4&lt;/p&gt;&lt;p&gt;&lt;i&gt;Rule cited:&lt;/i&gt; %5&lt;/p&gt;</source>
        <translation>&lt;h3&gt;%1 Evaluación de seguridad&lt;/h3&gt;&lt;p&gt;&lt;b&gt;%2&lt;/b&gt;, gravedad %3 de 5&lt;/p&gt;&lt;p&gt;%4&lt;/p&gt;&lt;p&gt;&lt;i&gt;Regla citada:&lt;/i&gt; %5&lt;/p&gt;</translation>
    </message>
    <message numerus="yes">
        <source>%n rule(s)</source>
        <translation>
            <numerusform>%n regla</numerusform>
            <numerusform>%n reglas</numerusform>
        </translation>
    </message>
    <message>
        <source>&lt;h3&gt;%1 Regulation rules&lt;/h3&gt;</source>
        <translation>&lt;h3&gt;%1 Reglas normativas&lt;/h3&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;%1 (%2)&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Principle:&lt;/b&gt; %3&lt;/p&gt;&lt;p&gt;&lt;b&gt;Check:&lt;/b&gt; %4&lt;/p&gt;&lt;p&gt;&lt;b&gt;Cites:&lt;/b&gt; %5&lt;/p&gt;</source>
        <translation>&lt;h3&gt;%1 (%2)&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Principio:&lt;/b&gt; %3&lt;/p&gt;&lt;p&gt;&lt;b&gt;Comprobación:&lt;/b&gt; %4&lt;/p&gt;&lt;p&gt;&lt;b&gt;Cita:&lt;/b&gt; %5&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Flags:&lt;/b&gt; %1&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Avisos:&lt;/b&gt; %1&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Clauses</source>
        <translation>Cláusulas</translation>
    </message>
    <message numerus="yes">
        <source>%n clause(s) retrieved (%1)</source>
        <translation>
            <numerusform>%n cláusula recuperada (%1)</numerusform>
            <numerusform>%n cláusulas recuperadas (%1)</numerusform>
        </translation>
    </message>
    <message>
        <source>&lt;h3&gt;Retrieved clauses&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Query:&lt;/b&gt; %1&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Cláusulas recuperadas&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Consulta:&lt;/b&gt; %1&lt;/p&gt;</translation>
    </message>
    <message>
        <source>score %1: %2</source>
        <translation>puntuación %1: %2</translation>
    </message>
    <message>
        <source>&lt;h3&gt;%1 Scene description&lt;/h3&gt;&lt;p&gt;%2&lt;/p&gt;</source>
        <translation>&lt;h3&gt;%1 Descripción de la escena&lt;/h3&gt;&lt;p&gt;%2&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Imagen</translation>
    </message>
    <message>
        <source>&lt;p&gt;Frame %1, %2 × %3 px&lt;/p&gt;</source>
        <translation>&lt;p&gt;Fotograma %1, %2 × %3 px&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Error</translation>
    </message>
    <message>
        <source>&lt;h3&gt;%1 %2&lt;/h3&gt;&lt;p&gt;%3&lt;/p&gt;&lt;p&gt;&lt;b&gt;Severity&lt;/b&gt; %4, &lt;b&gt;category&lt;/b&gt; %5, &lt;b&gt;status&lt;/b&gt; %6&lt;/p&gt;</source>
        <translation>&lt;h3&gt;%1 %2&lt;/h3&gt;&lt;p&gt;%3&lt;/p&gt;&lt;p&gt;&lt;b&gt;Gravedad&lt;/b&gt; %4, &lt;b&gt;categoría&lt;/b&gt; %5, &lt;b&gt;estado&lt;/b&gt; %6&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Corrective action:&lt;/b&gt; %1&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Acción correctiva:&lt;/b&gt; %1&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Skipped</source>
        <translation>Omitido</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Not analysed&lt;/h3&gt;&lt;p&gt;%1&lt;/p&gt;&lt;p&gt;&lt;i&gt;Frame selection:&lt;/i&gt; %2&lt;/p&gt;</source>
        <translation>&lt;h3&gt;No analizado&lt;/h3&gt;&lt;p&gt;%1&lt;/p&gt;&lt;p&gt;&lt;i&gt;Selección de fotogramas:&lt;/i&gt; %2&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::Verdict</name>
    <message>
        <source>pending</source>
        <translation>pendiente</translation>
    </message>
    <message>
        <source>safe</source>
        <translation>seguro</translation>
    </message>
    <message>
        <source>unsafe</source>
        <translation>inseguro</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fallido</translation>
    </message>
    <message>
        <source>skipped</source>
        <translation>omitido</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::VerdictTimeline</name>
    <message>
        <source>Verdict timeline</source>
        <translation>Línea de tiempo de veredictos</translation>
    </message>
    <message>
        <source>No frames yet</source>
        <translation>Todavía no hay fotogramas</translation>
    </message>
    <message>
        <source>Frame %1 at %2: %3</source>
        <translation>Fotograma %1 a %2: %3</translation>
    </message>
    <message>
        <source> (severity %1)</source>
        <translation> (gravedad %1)</translation>
    </message>
    <message>
        <source>, set by a person</source>
        <translation>, fijado por una persona</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::VideoImportJob</name>
    <message>
        <source>The video file %1 was not found. Check that the drive is plugged in and choose the file again.</source>
        <translation>No se encontró el archivo de vídeo %1. Compruebe que la unidad está conectada y vuelva a elegir el archivo.</translation>
    </message>
    <message>
        <source>SiteWalk cannot read %1 as a video: it is not a format it can decode (MP4/H.264, AVI/MJPG, MKV, MOV) or the file is damaged. Copy it again from the camera, or re-encode it (for example: ffmpeg -i input -c:v libx264 output.mp4) and import the new file.</source>
        <translation>SiteWalk no puede leer %1 como vídeo: no es un formato que sepa decodificar (MP4/H.264, AVI/MJPG, MKV, MOV) o el archivo está dañado. Cópielo de nuevo desde la cámara, o vuelva a codificarlo (por ejemplo: ffmpeg -i entrada -c:v libx264 salida.mp4) e importe el archivo nuevo.</translation>
    </message>
    <message>
        <source>Cannot create the inspection folder: %1 Choose a folder you can write to, with free space.</source>
        <translation>No se puede crear la carpeta de la inspección: %1 Elija una carpeta en la que pueda escribir y con espacio libre.</translation>
    </message>
    <message>
        <source>No frame of %1 could be stored: %2</source>
        <translation>No se pudo guardar ningún fotograma de %1: %2</translation>
    </message>
    <message numerus="yes">
        <source>Import cancelled: the %n frame(s) decoded so far are kept.</source>
        <translation>
            <numerusform>Importación cancelada: se conserva el %n fotograma decodificado hasta ahora.</numerusform>
            <numerusform>Importación cancelada: se conservan los %n fotogramas decodificados hasta ahora.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 ends early or is damaged after %2 s: the %n frame(s) up to there were imported and kept, and the analysis can run on them. To get the rest, copy the video again from the camera and import it once more.</source>
        <translation>
            <numerusform>%1 termina antes de tiempo o está dañado a partir de %2 s: se importó y se conserva el %n fotograma hasta ese punto, y el análisis puede trabajar con él. Para obtener el resto, copie de nuevo el vídeo desde la cámara e impórtelo otra vez.</numerusform>
            <numerusform>%1 termina antes de tiempo o está dañado a partir de %2 s: se importaron y se conservan los %n fotogramas hasta ese punto, y el análisis puede trabajar con ellos. Para obtener el resto, copie de nuevo el vídeo desde la cámara e impórtelo otra vez.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::VoxelLayer</name>
    <message>
        <source>The OctoMap file %1 cannot be read.</source>
        <translation>No se puede leer el archivo OctoMap %1.</translation>
    </message>
    <message>
        <source>%1 is not an OctoMap binary file (.bt) or is damaged; the voxels are drawn from the point map instead.</source>
        <translation>%1 no es un archivo binario de OctoMap (.bt) o está dañado; los vóxeles se dibujan a partir del mapa de puntos.</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::VtkSceneRenderer</name>
    <message>
        <source>The 3D view needs an X display (run under a desktop session or xvfb-run).</source>
        <translation>La vista 3D necesita una pantalla X (ejecútelo en una sesión de escritorio o con xvfb-run).</translation>
    </message>
    <message>
        <source>VTK could not create an OpenGL window.</source>
        <translation>VTK no pudo crear una ventana OpenGL.</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::VtkView</name>
    <message>
        <source>Preparing the 3D view…</source>
        <translation>Preparando la vista 3D…</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::WalkThrough</name>
    <message>
        <source>No camera found: plug one in or choose another source</source>
        <translation>No se encontró ninguna cámara: conecte una o elija otra fuente</translation>
    </message>
    <message>
        <source>The camera stopped: %1. Check its cable, then start the walk-through again.</source>
        <translation>La cámara se detuvo: %1. Revise su cable y vuelva a iniciar el recorrido.</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::WaypointList</name>
    <message>
        <source>The waypoint file is not valid JSON (%1).</source>
        <translation>El archivo de puntos de ruta no es JSON válido (%1).</translation>
    </message>
    <message>
        <source>This is not a SiteWalk waypoint file.</source>
        <translation>No es un archivo de puntos de ruta de SiteWalk.</translation>
    </message>
    <message>
        <source>A waypoint in the file has no x or y.</source>
        <translation>Un punto de ruta del archivo no tiene x o y.</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>No se puede escribir %1: %2</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>No se puede leer %1: %2</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::WebhookDialog</name>
    <message>
        <source>Webhook</source>
        <translation>Webhook</translation>
    </message>
    <message>
        <source>SiteWalk can tell a site office&apos;s system when this inspection&apos;s report is ready and when a finding&apos;s status changes: it sends a JSON event to the address below, signed with the secret you share with that system. Events wait while it is unreachable.</source>
        <translation>SiteWalk puede avisar al sistema de la oficina de obra cuando el informe de esta inspección está listo y cuando cambia el estado de un hallazgo: envía un evento JSON a la dirección de abajo, firmado con el secreto que comparte con ese sistema. Los eventos esperan mientras no se pueda alcanzar.</translation>
    </message>
    <message>
        <source>https://example.com/sitewalk</source>
        <translation>https://example.com/sitewalk</translation>
    </message>
    <message>
        <source>Leave empty to keep the current secret</source>
        <translation>Déjelo vacío para conservar el secreto actual</translation>
    </message>
    <message>
        <source>At least %1 characters</source>
        <translation>Al menos %1 caracteres</translation>
    </message>
    <message>
        <source>From file…</source>
        <translation>Desde un archivo…</translation>
    </message>
    <message numerus="yes">
        <source>Also send the %n event(s) recorded while no webhook was set</source>
        <translation>
            <numerusform>Enviar también el evento registrado mientras no había webhook</numerusform>
            <numerusform>Enviar también los %n eventos registrados mientras no había webhook</numerusform>
        </translation>
    </message>
    <message>
        <source>Allow plain http:// to another machine (events travel unencrypted)</source>
        <translation>Permitir http:// sin cifrar a otra máquina (los eventos viajan sin cifrar)</translation>
    </message>
    <message>
        <source>Address:</source>
        <translation>Dirección:</translation>
    </message>
    <message>
        <source>Secret:</source>
        <translation>Secreto:</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Guardar</translation>
    </message>
    <message>
        <source>Remove webhook</source>
        <translation>Quitar el webhook</translation>
    </message>
    <message>
        <source>The file that holds the webhook secret</source>
        <translation>El archivo que contiene el secreto del webhook</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>No se puede leer %1: %2</translation>
    </message>
</context>
<context>
    <name>sitewalk::runtime::AiWorker</name>
    <message>
        <source>The recording for Foxglove could not go on: %1</source>
        <translation>La grabación para Foxglove no pudo continuar: %1</translation>
    </message>
    <message>
        <source>%1 down</source>
        <translation>%1 sin respuesta</translation>
    </message>
    <message>
        <source>%1 busy %2 of %3</source>
        <translation>%1 ocupado %2 de %3</translation>
    </message>
    <message>
        <source>Model servers: %1</source>
        <translation>Servidores de modelos: %1</translation>
    </message>
    <message>
        <source>The SLAM map could not be recorded with the inspection: %1</source>
        <translation>El mapa SLAM no pudo registrarse con la inspección: %1</translation>
    </message>
    <message>
        <source>The inspection could not be created in %1: %2. Frames are not being recorded; check the folder in the settings or free some disk space.</source>
        <translation>No se pudo crear la inspección en %1: %2. No se están guardando fotogramas; revise la carpeta en la configuración o libere espacio en el disco.</translation>
    </message>
    <message>
        <source>A frame could not be saved: %1</source>
        <translation>No se pudo guardar un fotograma: %1</translation>
    </message>
    <message>
        <source>The analysis cannot start: %1</source>
        <translation>El análisis no puede empezar: %1</translation>
    </message>
    <message>
        <source>Hybrid retrieval is not available (%1), so regulations are found by keywords only; the analysis goes on. To use it, pull the embedding model with `ollama pull %2` and check that Ollama is running, or choose Keywords in Settings.</source>
        <translation>La búsqueda híbrida no está disponible (%1), así que las normas se buscan solo por palabras clave; el análisis continúa. Para usarla, descargue el modelo de embeddings con `ollama pull %2` y compruebe que Ollama está en marcha, o elija Palabras clave en Configuración.</translation>
    </message>
    <message>
        <source>Frame %1 could not be analysed: %2. It is marked failed; Mission ▸ Retry analysis tries again.</source>
        <translation>No se pudo analizar el fotograma %1: %2. Queda marcado como fallido; Misión ▸ Reintentar análisis lo intenta de nuevo.</translation>
    </message>
    <message>
        <source>no answer</source>
        <translation>sin respuesta</translation>
    </message>
    <message numerus="yes">
        <source>The analysis stopped: %1 %n frame(s) wait for analysis; they are kept and analysed when you retry (Mission ▸ Retry analysis) or when Ollama answers again.</source>
        <translation>
            <numerusform>El análisis se detuvo: %1 %n fotograma espera el análisis; se conserva y se analiza cuando lo reintente (Misión ▸ Reintentar análisis) o cuando Ollama vuelva a responder.</numerusform>
            <numerusform>El análisis se detuvo: %1 %n fotogramas esperan el análisis; se conservan y se analizan cuando lo reintente (Misión ▸ Reintentar análisis) o cuando Ollama vuelva a responder.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sitewalk::runtime::AutonomyWorker</name>
    <message>
        <source>There is no map to save yet: SLAM has not had a LiDAR sweep.</source>
        <translation>Aún no hay mapa que guardar: SLAM no ha recibido ningún barrido del LiDAR.</translation>
    </message>
    <message>
        <source>relocalized</source>
        <translation>relocalizado</translation>
    </message>
    <message>
        <source>starting</source>
        <translation>iniciando</translation>
    </message>
    <message>
        <source>tracking</source>
        <translation>siguiendo</translation>
    </message>
    <message>
        <source>degraded</source>
        <translation>degradado</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>perdido</translation>
    </message>
    <message numerus="yes">
        <source>%1 (%n sweep(s) dropped)</source>
        <translation>
            <numerusform>%1 (%n barrido descartado)</numerusform>
            <numerusform>%1 (%n barridos descartados)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sitewalk::runtime::LiveRuntime</name>
    <message>
        <source>The recording for Foxglove stopped: %1</source>
        <translation>La grabación para Foxglove se detuvo: %1</translation>
    </message>
    <message>
        <source>The SLAM map was not saved with the inspection: %1</source>
        <translation>El mapa SLAM no se guardó con la inspección: %1</translation>
    </message>
</context>
<context>
    <name>sitewalk::runtime::RobotWorker</name>
    <message>
        <source>No robot is configured.</source>
        <translation>No hay ningún robot configurado.</translation>
    </message>
    <message>
        <source>Could not create the robot link: %1</source>
        <translation>No se pudo crear el enlace con el robot: %1</translation>
    </message>
    <message>
        <source>This robot link is not available in this build.</source>
        <translation>Este enlace con el robot no está disponible en esta versión.</translation>
    </message>
    <message>
        <source>Move</source>
        <translation>Mover</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Parar</translation>
    </message>
    <message>
        <source>Emergency stop</source>
        <translation>Parada de emergencia</translation>
    </message>
    <message>
        <source>No robot is connected.</source>
        <translation>No hay ningún robot conectado.</translation>
    </message>
    <message>
        <source>Stand up</source>
        <translation>Levantarse</translation>
    </message>
    <message>
        <source>Lie down</source>
        <translation>Tumbarse</translation>
    </message>
    <message>
        <source>Balance stand</source>
        <translation>De pie en equilibrio</translation>
    </message>
</context>
<context>
    <name>sitewalk::runtime::Verdict</name>
    <message>
        <source>Not analysed: nearly the same image and place as the frame before it.</source>
        <translation>No analizado: casi la misma imagen y el mismo lugar que el fotograma anterior.</translation>
    </message>
</context>
<context>
    <name>sitewalk::runtime::Webhook</name>
    <message>
        <source>&apos;%1&apos; is not a webhook address; give one like https://example.com/sitewalk or http://127.0.0.1:8080/hook.</source>
        <translation>&apos;%1&apos; no es una dirección de webhook; indique una como https://example.com/sitewalk o http://127.0.0.1:8080/hook.</translation>
    </message>
    <message>
        <source>The webhook address %1 holds a user name or password; leave them out: the events are signed with the secret instead.</source>
        <translation>La dirección del webhook %1 contiene un usuario o una contraseña; quítelos: los eventos se firman con el secreto.</translation>
    </message>
    <message>
        <source>The webhook %1 is another machine reached over plain HTTP: the events would leave this machine unencrypted. Use an https:// address, or http://127.0.0.1 for a receiver on this machine.</source>
        <translation>El webhook %1 es otra máquina a la que se llega por HTTP sin cifrar: los eventos saldrían de esta máquina sin cifrar. Use una dirección https://, o http://127.0.0.1 para un receptor en esta máquina.</translation>
    </message>
    <message>
        <source>The webhook secret is too short (%1 characters): give one of at least %2, for example the output of &apos;openssl rand -hex 32&apos;.</source>
        <translation>El secreto del webhook es demasiado corto (%1 caracteres): indique uno de al menos %2, por ejemplo la salida de &apos;openssl rand -hex 32&apos;.</translation>
    </message>
    <message>
        <source>Cannot keep the webhook secret in %1: %2. Check that the folder can be written.</source>
        <translation>No se puede guardar el secreto del webhook en %1: %2. Compruebe que se puede escribir en la carpeta.</translation>
    </message>
    <message numerus="yes">
        <source>Webhook: none set (%n event(s) kept, not sent)</source>
        <translation>
            <numerusform>Webhook: ninguno (%n evento guardado, sin enviar)</numerusform>
            <numerusform>Webhook: ninguno (%n eventos guardados, sin enviar)</numerusform>
        </translation>
    </message>
    <message>
        <source>Webhook: none set</source>
        <translation>Webhook: ninguno</translation>
    </message>
    <message>
        <source>Webhook: %1 sent, %2 waiting</source>
        <translation>Webhook: %1 enviados, %2 en espera</translation>
    </message>
    <message numerus="yes">
        <source>, %n refused by the receiver</source>
        <translation>
            <numerusform>, %n rechazado por el receptor</numerusform>
            <numerusform>, %n rechazados por el receptor</numerusform>
        </translation>
    </message>
    <message>
        <source> (next try in %1 s)</source>
        <translation> (próximo intento en %1 s)</translation>
    </message>
    <message>
        <source>Last problem: %1</source>
        <translation>Último problema: %1</translation>
    </message>
    <message>
        <source>no answer within %1 s</source>
        <translation>sin respuesta en %1 s</translation>
    </message>
    <message>
        <source>Webhook events cannot be sent: %1</source>
        <translation>No se pueden enviar los eventos del webhook: %1</translation>
    </message>
    <message>
        <source>SiteWalk stopped before the webhook answered</source>
        <translation>SiteWalk se detuvo antes de que el webhook respondiera</translation>
    </message>
    <message>
        <source>the webhook answered with a redirect (HTTP %1 to %2), which SiteWalk does not follow: set the webhook to the address the events should go to</source>
        <translation>el webhook respondió con una redirección (HTTP %1 a %2), que SiteWalk no sigue: configure el webhook con la dirección a la que deben ir los eventos</translation>
    </message>
    <message>
        <source>nowhere</source>
        <translation>ninguna parte</translation>
    </message>
    <message>
        <source>the webhook refused the event: %1</source>
        <translation>el webhook rechazó el evento: %1</translation>
    </message>
    <message>
        <source>the webhook answered %1; trying again later</source>
        <translation>el webhook respondió %1; se intentará de nuevo más tarde</translation>
    </message>
    <message>
        <source>%1; trying again later</source>
        <translation>%1; se intentará de nuevo más tarde</translation>
    </message>
    <message>
        <source>the webhook could not be reached (%1); trying again later</source>
        <translation>no se pudo alcanzar el webhook (%1); se intentará de nuevo más tarde</translation>
    </message>
    <message>
        <source>no answer</source>
        <translation>sin respuesta</translation>
    </message>
    <message>
        <source>This computer has no secret for the webhook of this inspection (the folder was copied or the secret removed), so nothing is sent: set the webhook again on this computer (sitewalk-cli webhook set, or Edit ▸ Webhook in the console).</source>
        <translation>Este equipo no tiene el secreto del webhook de esta inspección (la carpeta se copió o el secreto se quitó), así que no se envía nada: configure el webhook de nuevo en este equipo (sitewalk-cli webhook set, o Editar ▸ Webhook en la consola).</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::FloorPlanView</name>
    <message>
        <source>map +y</source>
        <translation>+y del mapa</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>Open an inspection to see its floor plan.</source>
        <translation>Abra una inspección para ver su plano de planta.</translation>
    </message>
    <message>
        <source>No frame of this inspection has a position, so there is no plan to draw.</source>
        <translation>Ningún fotograma de esta inspección tiene posición: no hay plano que dibujar.</translation>
    </message>
    <message>
        <source>N</source>
        <comment>north arrow</comment>
        <translation>N</translation>
    </message>
    <message>
        <source>Legend</source>
        <translation>Leyenda</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>Planned path</source>
        <translation>Ruta planificada</translation>
    </message>
    <message>
        <source>Path walked</source>
        <translation>Recorrido hecho</translation>
    </message>
    <message>
        <source>Waiting for the map: it is drawn here as the robot walks.</source>
        <translation>Esperando el mapa: se dibuja aquí a medida que el robot camina.</translation>
    </message>
</context>
<context>
    <name>HazardIcon</name>
    <message>
        <source>Hazard</source>
        <translation>Peligro</translation>
    </message>
    <message>
        <source>Falls</source>
        <translation>Caídas</translation>
    </message>
    <message>
        <source>Housekeeping</source>
        <translation>Orden y limpieza</translation>
    </message>
    <message>
        <source>Protective equipment</source>
        <translation>Equipo de protección</translation>
    </message>
    <message>
        <source>Electrical</source>
        <translation>Eléctrico</translation>
    </message>
    <message>
        <source>Struck by objects</source>
        <translation>Golpes por objetos</translation>
    </message>
    <message>
        <source>Other hazard</source>
        <translation>Otro peligro</translation>
    </message>
</context>
<context>
    <name>sitewalk::gui::FoxgloveRecordAction</name>
    <message>
        <source>Record for Foxglove</source>
        <translation>Grabar para Foxglove</translation>
    </message>
    <message>
        <source>MCAP recordings (*.mcap)</source>
        <translation>Grabaciones MCAP (*.mcap)</translation>
    </message>
    <message>
        <source>Recording for Foxglove could not start: %1</source>
        <translation>La grabación para Foxglove no pudo empezar: %1</translation>
    </message>
    <message>
        <source>Recording for Foxglove into %1: every LiDAR sweep, frame and verdict from now on. Uncheck File ▸ Record for Foxglove to finish the file.</source>
        <translation>Grabando para Foxglove en %1: cada barrido LiDAR, fotograma y veredicto desde ahora. Desmarque Archivo ▸ Grabar para Foxglove para terminar el archivo.</translation>
    </message>
    <message>
        <source>The recording for Foxglove could not be finished: %1</source>
        <translation>La grabación para Foxglove no se pudo terminar: %1</translation>
    </message>
    <message>
        <source>Recorded for Foxglove in %1: %2 LiDAR sweeps, %3 frames, %4 verdicts.</source>
        <translation>Grabado para Foxglove en %1: %2 barridos LiDAR, %3 fotogramas, %4 veredictos.</translation>
    </message>
    <message>
        <source>&amp;Record for Foxglove…</source>
        <translation>&amp;Grabar para Foxglove…</translation>
    </message>
    <message>
        <source>Record the live walk as an MCAP file for Foxglove while it runs.</source>
        <translation>Grabar el recorrido en directo como archivo MCAP para Foxglove mientras se hace.</translation>
    </message>
</context>
<context>
    <name>HazardState</name>
    <message>
        <source>New</source>
        <translation>Nuevo</translation>
    </message>
    <message>
        <source>Seen again</source>
        <translation>Visto de nuevo</translation>
    </message>
    <message>
        <source>Not seen where it was</source>
        <translation>No visto donde estaba</translation>
    </message>
    <message>
        <source>Not covered this visit</source>
        <translation>No cubierto en esta visita</translation>
    </message>
    <message>
        <source>Resolved</source>
        <translation>Resuelto</translation>
    </message>
    <message>
        <source>False alarm</source>
        <translation>Falsa alarma</translation>
    </message>
</context>
</TS>
