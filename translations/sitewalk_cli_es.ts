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
    <name>sitewalk::cli</name>
    <message>
        <source>Report saying the analysis failed: %1</source>
        <translation>Informe que dice que el análisis falló: %1</translation>
    </message>
    <message>
        <source>With --record: keep at most this many points of each LiDAR sweep (evenly thinned; default 4096).</source>
        <translation>Con --record: conservar como mucho tantos puntos de cada barrido LiDAR (reducidos de forma uniforme; 4096 por omisión).</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: --record-points needs --record FILE.mcap.</source>
        <translation>sitewalk-cli mission: --record-points necesita --record ARCHIVO.mcap.</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: --record-points takes a whole number of points from 1 to 1000000.</source>
        <translation>sitewalk-cli mission: --record-points admite un número entero de puntos de 1 a 1000000.</translation>
    </message>
    <message>
        <source>Also record the walk for Foxglove as it runs: every LiDAR sweep, camera frame, transform and verdict into this MCAP file.</source>
        <translation>Grabar también el recorrido para Foxglove mientras se hace: cada barrido LiDAR, fotograma, transformación y veredicto en este archivo MCAP.</translation>
    </message>
    <message>
        <source>Recorded for Foxglove in %1: %2 LiDAR sweeps, %3 frames, %4 verdicts, %5 bytes.</source>
        <translation>Grabado para Foxglove en %1: %2 barridos LiDAR, %3 fotogramas, %4 veredictos, %5 bytes.</translation>
    </message>
    <message>
        <source>--servers names the file --server reads; give --server NAME too.</source>
        <translation>--servers indica el archivo que lee --server; indique también --server NOMBRE.</translation>
    </message>
    <message>
        <source>--server: the servers file %1 has no server named &apos;%2&apos;.</source>
        <translation>--server: el archivo de servidores %1 no tiene ningún servidor llamado &apos;%2&apos;.</translation>
    </message>
    <message>
        <source>--server and --servers take the addresses and APIs from the servers file: leave out --endpoint and --protocol.</source>
        <translation>--server y --servers toman las direcciones y las API del archivo de servidores: no indique --endpoint ni --protocol.</translation>
    </message>
    <message>
        <source>The servers file %1 lists no server; add one.</source>
        <translation>El archivo de servidores %1 no contiene ningún servidor; añada uno.</translation>
    </message>
    <message>
        <source>--protocol takes ollama or openai.</source>
        <translation>--protocol admite ollama u openai.</translation>
    </message>
    <message>
        <source>Use the servers of this file, each stage those it names (see &apos;sitewalk-cli servers&apos;); with --server, the file it reads (default: %1).</source>
        <translation>Usar los servidores de este archivo, cada etapa los que nombra para ella (vea &apos;sitewalk-cli servers&apos;); con --server, el archivo que lee (por defecto: %1).</translation>
    </message>
    <message>
        <source>Use this server of the servers file instead of --endpoint: its address, API, capacity and kept API key (see &apos;sitewalk-cli servers&apos;).</source>
        <translation>Usar este servidor del archivo de servidores en lugar de --endpoint: su dirección, API, capacidad y clave de API guardada (vea &apos;sitewalk-cli servers&apos;).</translation>
    </message>
    <message>
        <source>The endpoint&apos;s API: ollama (default), or openai for an OpenAI-compatible engine (vLLM, llama.cpp&apos;s llama-server, LM Studio, TGI).</source>
        <translation>La API del servidor: ollama (por defecto), u openai para un motor compatible con OpenAI (vLLM, llama-server de llama.cpp, LM Studio, TGI).</translation>
    </message>
    <message>
        <source>The model servers the analysis uses, and their API keys: list, key</source>
        <translation>Los servidores de modelos que usa el análisis y sus claves de API: list, key</translation>
    </message>
    <message>
        <source>sitewalk-cli servers: say list or key. See &apos;sitewalk-cli servers --help&apos;.</source>
        <translation>sitewalk-cli servers: indique list o key. Vea &apos;sitewalk-cli servers --help&apos;.</translation>
    </message>
    <message>
        <source>Usage: sitewalk-cli servers list|key [options]
  list [--servers FILE] [--json]         the model servers and their stages
  key NAME --from-file FILE|--stdin      keep a server&apos;s API key
  key NAME --clear                       forget it
The servers file is described in the README (&quot;Several model servers&quot;).</source>
        <translation>Uso: sitewalk-cli servers list|key [opciones]
  list [--servers ARCHIVO] [--json]      los servidores de modelos y sus etapas
  key NOMBRE --from-file ARCHIVO|--stdin guardar la clave de API de un servidor
  key NOMBRE --clear                     olvidarla
El archivo de servidores se describe en el README («Several model servers»).</translation>
    </message>
    <message>
        <source>The key of %1 is kept in %2 (readable by you only).</source>
        <translation>La clave de %1 se guarda en %2 (legible solo por usted).</translation>
    </message>
    <message>
        <source>cannot keep the key in %1: %2</source>
        <translation>no se puede guardar la clave en %1: %2</translation>
    </message>
    <message>
        <source>the key has more than one line; give the key alone.</source>
        <translation>la clave tiene más de una línea; indique solo la clave.</translation>
    </message>
    <message>
        <source>the key is empty; nothing was kept.</source>
        <translation>la clave está vacía; no se guardó nada.</translation>
    </message>
    <message>
        <source>cannot read the key file %1: %2</source>
        <translation>no se puede leer el archivo de clave %1: %2</translation>
    </message>
    <message>
        <source>The key of %1 is forgotten.</source>
        <translation>La clave de %1 se ha olvidado.</translation>
    </message>
    <message>
        <source>sitewalk-cli servers key: &apos;%1&apos; is not a server name (letters, digits, dots, dashes, underscores).</source>
        <translation>sitewalk-cli servers key: &apos;%1&apos; no es un nombre de servidor (letras, dígitos, puntos, guiones, guiones bajos).</translation>
    </message>
    <message>
        <source>sitewalk-cli servers key: give the server&apos;s name and one of --from-file FILE, --stdin or --clear. See --help.</source>
        <translation>sitewalk-cli servers key: indique el nombre del servidor y uno de --from-file ARCHIVO, --stdin o --clear. Vea --help.</translation>
    </message>
    <message>
        <source>Forget the server&apos;s key.</source>
        <translation>Olvidar la clave del servidor.</translation>
    </message>
    <message>
        <source>Read the key from standard input (one line).</source>
        <translation>Leer la clave de la entrada estándar (una línea).</translation>
    </message>
    <message>
        <source>Read the key from this file.</source>
        <translation>Leer la clave de este archivo.</translation>
    </message>
    <message>
        <source>The server&apos;s name in the servers file.</source>
        <translation>El nombre del servidor en el archivo de servidores.</translation>
    </message>
    <message>
        <source>Keep the API key of a model server (an OpenAI-compatible engine started with --api-key, or a proxy in front of Ollama). It is sent as a bearer token and kept in %1, readable by you only.</source>
        <translation>Guarda la clave de API de un servidor de modelos (un motor compatible con OpenAI iniciado con --api-key, o un proxy delante de Ollama). Se envía como token bearer y se guarda en %1, legible solo por usted.</translation>
    </message>
    <message>
        <source>Warning: other users can read this key&apos;s file; set it again with &apos;sitewalk-cli servers key&apos; to make it private.</source>
        <translation>Aviso: otros usuarios pueden leer el archivo de esta clave; guárdela de nuevo con &apos;sitewalk-cli servers key&apos; para que sea privada.</translation>
    </message>
    <message>
        <source>Warning: this server is another machine reached over plain HTTP: camera frames and site descriptions would travel unencrypted. Use https:// (or a tunnel) for it.</source>
        <translation>Aviso: este servidor es otra máquina a la que se llega por HTTP sin cifrar: los fotogramas de la cámara y las descripciones de la obra viajarían sin cifrar. Use https:// (o un túnel) para él.</translation>
    </message>
    <message>
        <source>no key</source>
        <translation>sin clave</translation>
    </message>
    <message>
        <source>key kept</source>
        <translation>clave guardada</translation>
    </message>
    <message>
        <source>stages: %1</source>
        <translation>etapas: %1</translation>
    </message>
    <message>
        <source>capacity %1</source>
        <translation>capacidad %1</translation>
    </message>
    <message>
        <source>Model servers (%1):</source>
        <translation>Servidores de modelos (%1):</translation>
    </message>
    <message>
        <source>No servers file (%1): every stage uses the one Ollama given with --endpoint (default http://127.0.0.1:11434).</source>
        <translation>No hay archivo de servidores (%1): todas las etapas usan el único Ollama indicado con --endpoint (por defecto http://127.0.0.1:11434).</translation>
    </message>
    <message>
        <source>there is no servers file %1.</source>
        <translation>no existe el archivo de servidores %1.</translation>
    </message>
    <message>
        <source>The servers file (default: %1).</source>
        <translation>El archivo de servidores (por defecto: %1).</translation>
    </message>
    <message>
        <source>Show the model servers, the stages that use each, and whether a key is kept for it.</source>
        <translation>Muestra los servidores de modelos, las etapas que usan cada uno y si se guarda una clave para él.</translation>
    </message>
    <message>
        <source>The SLAM map was not saved:</source>
        <translation>El mapa SLAM no se guardó:</translation>
    </message>
    <message>
        <source>SLAM map saved in %1; frames stored with the SLAM pose, %2 m RMS from the truth.</source>
        <translation>Mapa SLAM guardado en %1; fotogramas guardados con la pose de SLAM, a %2 m RMS de la verdad.</translation>
    </message>
    <message>
        <source>Usage: sitewalk-cli &lt;command&gt; [options]</source>
        <translation>Uso: sitewalk-cli &lt;orden&gt; [opciones]</translation>
    </message>
    <message>
        <source>SiteWalk %1: construction-site safety inspection with a Unitree Go2,
headless. Everything runs on this machine.</source>
        <translation>SiteWalk %1: inspección de seguridad en obra con un Unitree Go2,
sin ventana. Todo se ejecuta en este equipo.</translation>
    </message>
    <message>
        <source>Commands:</source>
        <translation>Órdenes:</translation>
    </message>
    <message>
        <source>Run &apos;sitewalk-cli &lt;command&gt; --help&apos; for a command&apos;s options.</source>
        <translation>Ejecute &apos;sitewalk-cli &lt;orden&gt; --help&apos; para ver las opciones de una orden.</translation>
    </message>
    <message>
        <source>Options:</source>
        <translation>Opciones:</translation>
    </message>
    <message>
        <source>Show this help</source>
        <translation>Mostrar esta ayuda</translation>
    </message>
    <message>
        <source>Show the version</source>
        <translation>Mostrar la versión</translation>
    </message>
    <message>
        <source>Language: set SITEWALK_LANG=es for Spanish, en for English (default: the system&apos;s).</source>
        <translation>Idioma: defina SITEWALK_LANG=es para español, en para inglés (por defecto: el del sistema).</translation>
    </message>
    <message>
        <source>sitewalk-cli: unknown command &apos;%1&apos;. Run &apos;sitewalk-cli --help&apos; for the list.</source>
        <translation>sitewalk-cli: orden desconocida &apos;%1&apos;. Ejecute &apos;sitewalk-cli --help&apos; para ver la lista.</translation>
    </message>
    <message>
        <source>Show an inspection&apos;s summary and check its database</source>
        <translation>Mostrar el resumen de una inspección y comprobar su base de datos</translation>
    </message>
    <message>
        <source>Show where SiteWalk keeps its data and yours</source>
        <translation>Mostrar dónde guarda SiteWalk sus datos y los suyos</translation>
    </message>
    <message>
        <source>Export an inspection: pdf, html, md, csv, json, bcf or mcap; its map: las, ply, pcd, rosmap or png</source>
        <translation>Exportar una inspección: pdf, html, md, csv, json, bcf o mcap; su mapa: las, ply, pcd, rosmap o png</translation>
    </message>
    <message>
        <source>Restore an inspection from its JSON export</source>
        <translation>Restaurar una inspección desde su exportación JSON</translation>
    </message>
    <message>
        <source>Show the regulation clauses a hazard description retrieves</source>
        <translation>Mostrar las cláusulas de la normativa que recupera una descripción de peligro</translation>
    </message>
    <message>
        <source>Score verdicts, hazards and findings against the truth, beside the paper&apos;s figures</source>
        <translation>Puntuar veredictos, peligros y hallazgos frente a la verdad, junto a las cifras del artículo</translation>
    </message>
    <message>
        <source>Analyse a video with the four AI stages on local Ollama</source>
        <translation>Analizar un vídeo con las cuatro etapas de IA en Ollama local</translation>
    </message>
    <message>
        <source>Run an inspection walk on the simulator and store its frames</source>
        <translation>Hacer un recorrido de inspección en el simulador y guardar sus fotogramas</translation>
    </message>
    <message>
        <source>Connect to a Unitree Go2 over DDS: state, LiDAR, camera, one command</source>
        <translation>Conectar con un Unitree Go2 por DDS: estado, LiDAR, cámara, una orden</translation>
    </message>
    <message>
        <source>Show an inspection&apos;s summary and check its database.</source>
        <translation>Mostrar el resumen de una inspección y comprobar su base de datos.</translation>
    </message>
    <message>
        <source>The inspection folder.</source>
        <translation>La carpeta de la inspección.</translation>
    </message>
    <message>
        <source>Print the summary as JSON.</source>
        <translation>Mostrar el resumen en JSON.</translation>
    </message>
    <message>
        <source>sitewalk-cli info: give one inspection folder. See --help.</source>
        <translation>sitewalk-cli info: indique una carpeta de inspección. Vea --help.</translation>
    </message>
    <message>
        <source>Inspection %1
  site: %2
  source: %3 (%4)
  frames: %5, assessed %6, unsafe %7, failed %8
  findings: %9</source>
        <translation>Inspección %1
  obra: %2
  origen: %3 (%4)
  fotogramas: %5, evaluados %6, inseguros %7, fallidos %8
  hallazgos: %9</translation>
    </message>
    <message>
        <source>database: %1</source>
        <translation>base de datos: %1</translation>
    </message>
    <message>
        <source>Show where SiteWalk reads its data and keeps yours.</source>
        <translation>Mostrar dónde lee SiteWalk sus datos y dónde guarda los suyos.</translation>
    </message>
    <message>
        <source>Print as JSON.</source>
        <translation>Mostrar en JSON.</translation>
    </message>
    <message>
        <source>Program data (scenes, prompts, regulations): %1
Inspections: %2
Settings: %3</source>
        <translation>Datos del programa (escenas, instrucciones, normativa): %1
Inspecciones: %2
Ajustes: %3</translation>
    </message>
    <message>
        <source>Export an inspection as a report (pdf, html, md), a checklist (csv), its full trace (json), issues for BIM tools (bcf, a BCF 2.1 .bcfzip) or a recording for Foxglove (mcap); or its map: the LiDAR points (las, ply, pcd) or the floor plan (rosmap: .yaml + .pgm for ROS/Nav2; png: with a .pgw world file).</source>
        <translation>Exportar una inspección como informe (pdf, html, md), lista de comprobación (csv), su trazabilidad completa (json), incidencias para herramientas BIM (bcf, un .bcfzip BCF 2.1) o una grabación para Foxglove (mcap); o su mapa: los puntos LiDAR (las, ply, pcd) o el plano de planta (rosmap: .yaml + .pgm para ROS/Nav2; png: con un archivo de georreferencia .pgw).</translation>
    </message>
    <message>
        <source>pdf, html, md, json, csv, bcf, mcap, las, ply, pcd, rosmap or png (default: from the --out extension).</source>
        <translation>pdf, html, md, json, csv, bcf, mcap, las, ply, pcd, rosmap o png (por defecto: según la extensión de --out).</translation>
    </message>
    <message>
        <source>The file to write.</source>
        <translation>El archivo que escribir.</translation>
    </message>
    <message>
        <source>JSON only: leave the frame images out (the file can&apos;t restore frames).</source>
        <translation>Solo JSON: dejar fuera las imágenes de los fotogramas (el archivo no podrá restaurarlos).</translation>
    </message>
    <message>
        <source>PDF only: add the table of every frame as an appendix.</source>
        <translation>Solo PDF: añadir como apéndice la tabla de todos los fotogramas.</translation>
    </message>
    <message>
        <source>No progress on stderr.</source>
        <translation>Sin progreso en stderr.</translation>
    </message>
    <message>
        <source>sitewalk-cli export: give one inspection folder and --out FILE. See --help.</source>
        <translation>sitewalk-cli export: indique una carpeta de inspección y --out ARCHIVO. Vea --help.</translation>
    </message>
    <message>
        <source>sitewalk-cli export: unknown format &apos;%1&apos;. Use pdf, html, md, json, csv, bcf or mcap, or for the map las, ply, pcd, rosmap or png.</source>
        <translation>sitewalk-cli export: formato desconocido &apos;%1&apos;. Use pdf, html, md, json, csv, bcf o mcap, o para el mapa las, ply, pcd, rosmap o png.</translation>
    </message>
    <message>
        <source>Exporting</source>
        <translation>Exportando</translation>
    </message>
    <message>
        <source>Wrote %1 (%2 bytes)</source>
        <translation>Escrito %1 (%2 bytes)</translation>
    </message>
    <message>
        <source>Restore an inspection from its JSON export into a new folder.</source>
        <translation>Restaurar una inspección desde su exportación JSON en una carpeta nueva.</translation>
    </message>
    <message>
        <source>The JSON export (sitewalk-cli export --format json).</source>
        <translation>La exportación JSON (sitewalk-cli export --format json).</translation>
    </message>
    <message>
        <source>The new inspection folder (absent or empty).</source>
        <translation>La carpeta nueva de la inspección (inexistente o vacía).</translation>
    </message>
    <message>
        <source>sitewalk-cli import: give one JSON file and --out DIR. See --help.</source>
        <translation>sitewalk-cli import: indique un archivo JSON y --out CARPETA. Vea --help.</translation>
    </message>
    <message>
        <source>sitewalk-cli import: cannot read %1.</source>
        <translation>sitewalk-cli import: no se puede leer %1.</translation>
    </message>
    <message>
        <source>Give the JSON file that sitewalk-cli export --format json wrote.</source>
        <translation>Indique el archivo JSON que escribió sitewalk-cli export --format json.</translation>
    </message>
    <message>
        <source>sitewalk-cli import: %1 is a folder, not an export.</source>
        <translation>sitewalk-cli import: %1 es una carpeta, no una exportación.</translation>
    </message>
    <message>
        <source>sitewalk-cli import: %1 is not a file but a device, pipe or socket.</source>
        <translation>sitewalk-cli import: %1 no es un archivo sino un dispositivo, una tubería o un socket.</translation>
    </message>
    <message>
        <source>sitewalk-cli import: %1 is larger than 4 GB, more than an export holds.</source>
        <translation>sitewalk-cli import: %1 ocupa más de 4 GB, más de lo que cabe en una exportación.</translation>
    </message>
    <message>
        <source>Importing</source>
        <translation>Importando</translation>
    </message>
    <message>
        <source>Imported %1 frames and %2 findings into %3</source>
        <translation>Importados %1 fotogramas y %2 hallazgos en %3</translation>
    </message>
    <message>
        <source>Show the regulation clauses that a hazard description retrieves.</source>
        <translation>Mostrar las cláusulas de la normativa que recupera una descripción de peligro.</translation>
    </message>
    <message>
        <source>A scene or hazard description, e.g. a caption.</source>
        <translation>Una descripción de escena o de peligro, p. ej. un pie de foto.</translation>
    </message>
    <message>
        <source>How many clauses to show (default 5).</source>
        <translation>Cuántas cláusulas mostrar (por defecto 5).</translation>
    </message>
    <message>
        <source>Show the clauses under a citation instead, e.g. 1926.1053(b).</source>
        <translation>Mostrar en su lugar las cláusulas de una cita, p. ej. 1926.1053(b).</translation>
    </message>
    <message>
        <source>The regulations folder (default: the installed one).</source>
        <translation>La carpeta de normativa (por defecto: la instalada).</translation>
    </message>
    <message>
        <source>Print JSON.</source>
        <translation>Mostrar en JSON.</translation>
    </message>
    <message>
        <source>sitewalk-cli retrieve: --k takes a number from 1 to 200.</source>
        <translation>sitewalk-cli retrieve: --k admite un número de 1 a 200.</translation>
    </message>
    <message>
        <source>sitewalk-cli retrieve: give a description to search for, e.g. sitewalk-cli retrieve &quot;worker on a ladder without a hard hat&quot;.</source>
        <translation>sitewalk-cli retrieve: indique una descripción que buscar, p. ej. sitewalk-cli retrieve &quot;worker on a ladder without a hard hat&quot;.</translation>
    </message>
    <message>
        <source>sitewalk-cli retrieve: no clause %1 in the corpus.</source>
        <translation>sitewalk-cli retrieve: no hay ninguna cláusula %1 en el corpus.</translation>
    </message>
    <message>
        <source>No clause shares a word with this description.</source>
        <translation>Ninguna cláusula comparte una palabra con esta descripción.</translation>
    </message>
    <message>
        <source>Score inspections against the truth: frame verdicts (confusion matrix, accuracy, precision, recall and F1), hazard categories, hazards, and findings against hazards, per scenario and overall, beside the paper&apos;s figures.</source>
        <translation>Puntuar inspecciones frente a la verdad: veredictos de los fotogramas (matriz de confusión, exactitud, precisión, exhaustividad y F1), categorías de peligro, peligros y hallazgos frente a peligros, por escenario y en total, junto a las cifras del artículo.</translation>
    </message>
    <message>
        <source>One or more inspection folders.</source>
        <translation>Una o varias carpetas de inspección.</translation>
    </message>
    <message>
        <source>A CSV file &apos;frame,label&apos; (frame index or image file name; safe|unsafe) used as the truth where given.</source>
        <translation>Un archivo CSV &apos;frame,label&apos; (índice del fotograma o nombre de la imagen; safe|unsafe) que se toma como verdad donde exista.</translation>
    </message>
    <message>
        <source>Use the inspector&apos;s override of a frame as its truth label.</source>
        <translation>Usar la corrección del inspector de un fotograma como su etiqueta de verdad.</translation>
    </message>
    <message>
        <source>sitewalk-cli eval: give one or more inspection folders. See --help.</source>
        <translation>sitewalk-cli eval: indique una o varias carpetas de inspección. Vea --help.</translation>
    </message>
    <message>
        <source>sitewalk-cli eval: cannot open %1: %2</source>
        <translation>sitewalk-cli eval: no se puede abrir %1: %2</translation>
    </message>
    <message>
        <source>no scene file of scene %1 was found</source>
        <translation>no se encontró el archivo de la escena %1</translation>
    </message>
    <message>
        <source>Warning: %1: %2 of %3 frames with ground truth were not scored (%4 skipped by the frame selection as near-duplicates, %5 never assessed, %6 failed); the paper&apos;s protocol scores every frame. To score every frame at 1 frame per second, run %7 and evaluate that folder.</source>
        <translation>Aviso: %1: %2 de %3 fotogramas con verdad de referencia no se puntuaron (%4 omitidos por la selección de fotogramas por casi duplicados, %5 nunca evaluados, %6 fallidos); el protocolo del artículo puntúa todos los fotogramas. Para puntuarlos todos a 1 fotograma por segundo, ejecute %7 y evalúe esa carpeta.</translation>
    </message>
    <message>
        <source>Note: %1 was recorded at %2 frames per second; the paper&apos;s protocol is 1 (sitewalk-cli mission --fps 1).</source>
        <translation>Nota: %1 se grabó a %2 fotogramas por segundo; el protocolo del artículo es 1 (sitewalk-cli mission --fps 1).</translation>
    </message>
    <message>
        <source>Note: %1: the category of hazard(s) %2 is not known (%3); they count as found by a verdict or finding of any category and are left out of the per-category figures.</source>
        <translation>Nota: %1: no se conoce la categoría de los peligros %2 (%3); cuentan como encontrados por un veredicto o hallazgo de cualquier categoría y quedan fuera de las cifras por categoría.</translation>
    </message>
    <message>
        <source>the scene does not list them</source>
        <translation>la escena no los incluye</translation>
    </message>
    <message>
        <source>Frames: each frame&apos;s verdict against the truth, unsafe the positive class (the paper&apos;s equations 1-4)</source>
        <translation>Fotogramas: el veredicto de cada fotograma frente a la verdad, «inseguro» la clase positiva (ecuaciones 1-4 del artículo)</translation>
    </message>
    <message>
        <source>Hazards and findings: hazards in view that a frame detects and that a finding reports; findings that are a real hazard; median distance from a finding&apos;s place to its hazard (m); mean overlap of B3&apos;s boxes with the true ones</source>
        <translation>Peligros y hallazgos: peligros a la vista que un fotograma detecta y que un hallazgo recoge; hallazgos que son un peligro real; distancia mediana del lugar de un hallazgo a su peligro (m); solapamiento medio de los recuadros de B3 con los reales</translation>
    </message>
    <message>
        <source>Per hazard category (frames: the category in view against verdicts unsafe in that category)</source>
        <translation>Por categoría de peligro (fotogramas: la categoría a la vista frente a los veredictos inseguros en esa categoría)</translation>
    </message>
    <message>
        <source>Per hazard (frame_recall: frames showing it, scored, that detect it)</source>
        <translation>Por peligro (frame_recall: fotogramas que lo muestran, puntuados, que lo detectan)</translation>
    </message>
    <message>
        <source>Frame recall beside the paper&apos;s (the paper&apos;s figures are quoted from it, not measured here)</source>
        <translation>Exhaustividad por fotograma junto a la del artículo (las cifras del artículo se citan de él, no se miden aquí)</translation>
    </message>
    <message>
        <source>ours</source>
        <translation>nuestra</translation>
    </message>
    <message>
        <source>paper</source>
        <translation>artículo</translation>
    </message>
    <message>
        <source>paper, GPT-4o</source>
        <translation>artículo, GPT-4o</translation>
    </message>
    <message>
        <source>%1: never in view, so not scored: %2</source>
        <translation>%1: nunca a la vista, sin puntuar: %2</translation>
    </message>
    <message>
        <source>No frame could be scored: no frame has a verdict yet. Run the AI analysis first (sitewalk-cli analyze, or mission without --no-ai).</source>
        <translation>No se pudo puntuar ningún fotograma: ninguno tiene veredicto todavía. Ejecute antes el análisis de IA (sitewalk-cli analyze, o mission sin --no-ai).</translation>
    </message>
    <message>
        <source>No frame could be scored: the assessed frames have no truth label. Give a labels file with --labels.</source>
        <translation>No se pudo puntuar ningún fotograma: los fotogramas evaluados no tienen etiqueta de verdad. Indique un archivo de etiquetas con --labels.</translation>
    </message>
    <message>
        <source>Analyse a site video: frames, captions, rules, assessments and a report.</source>
        <translation>Analizar un vídeo de obra: fotogramas, descripciones, reglas, evaluaciones y un informe.</translation>
    </message>
    <message>
        <source>The video file (any format OpenCV reads, e.g. MP4).</source>
        <translation>El archivo de vídeo (cualquier formato que lea OpenCV, p. ej. MP4).</translation>
    </message>
    <message>
        <source>The inspection folder to create (or to continue).</source>
        <translation>La carpeta de inspección que crear (o continuar).</translation>
    </message>
    <message>
        <source>Frames per second of video to analyse (default 1).</source>
        <translation>Fotogramas por segundo de vídeo que analizar (por defecto 1).</translation>
    </message>
    <message>
        <source>sitewalk-cli analyze: give one video and --out DIR. See --help.</source>
        <translation>sitewalk-cli analyze: indique un vídeo y --out CARPETA. Vea --help.</translation>
    </message>
    <message>
        <source>sitewalk-cli analyze: --fps takes a rate above 0 and up to 30.</source>
        <translation>sitewalk-cli analyze: --fps admite una frecuencia mayor que 0 y hasta 30.</translation>
    </message>
    <message>
        <source>Warning:</source>
        <translation>Aviso:</translation>
    </message>
    <message>
        <source>Continuing inspection %1 (%2 frames already there).</source>
        <translation>Continuando la inspección %1 (ya tiene %2 fotogramas).</translation>
    </message>
    <message>
        <source>Video: %1 x %2, %3 s at %4 fps.</source>
        <translation>Vídeo: %1 x %2, %3 s a %4 fps.</translation>
    </message>
    <message>
        <source>Extracting frames: %1/%2</source>
        <translation>Extrayendo fotogramas: %1/%2</translation>
    </message>
    <message>
        <source>Warning: the video ends early (truncated or damaged); %1 frame(s) were read.</source>
        <translation>Aviso: el vídeo termina antes de tiempo (cortado o dañado); se leyeron %1 fotograma(s).</translation>
    </message>
    <message>
        <source>Frames: %1 analysed, %2 skipped as near-duplicates, %3 unsafe, %4 failed; %5 model calls, %6 reused.</source>
        <translation>Fotogramas: %1 analizados, %2 saltados por casi repetidos, %3 inseguros, %4 fallidos; %5 llamadas al modelo, %6 reutilizadas.</translation>
    </message>
    <message>
        <source>Report (%1 findings): %2</source>
        <translation>Informe (%1 hallazgos): %2</translation>
    </message>
    <message>
        <source>The Ollama server (default http://127.0.0.1:11434).</source>
        <translation>El servidor Ollama (por defecto http://127.0.0.1:11434).</translation>
    </message>
    <message>
        <source>Models for B1,B2,B3,B4, comma-separated, or caption=..,rules=..,assess=..,report=.. (default gemma3:12b,llama3.3,gemma3:12b,deepseek-r1).</source>
        <translation>Modelos para B1,B2,B3,B4, separados por comas, o caption=..,rules=..,assess=..,report=.. (por defecto gemma3:12b,llama3.3,gemma3:12b,deepseek-r1).</translation>
    </message>
    <message>
        <source>Report format: formal, checklist or log (default formal).</source>
        <translation>Formato del informe: formal, checklist o log (por defecto formal).</translation>
    </message>
    <message>
        <source>Severity from which a frame is unsafe (1-5, default 4).</source>
        <translation>Gravedad a partir de la cual un fotograma es inseguro (1-5, por defecto 4).</translation>
    </message>
    <message>
        <source>Hold a lone unsafe frame between safe ones for review instead of reporting it.</source>
        <translation>Retener para revisión un fotograma inseguro aislado entre otros seguros en lugar de informarlo.</translation>
    </message>
    <message>
        <source>Analyse every frame (no skipping of near-duplicate views).</source>
        <translation>Analizar todos los fotogramas (sin saltar vistas casi repetidas).</translation>
    </message>
    <message>
        <source>Seconds to wait for a model&apos;s first token (default 60).</source>
        <translation>Segundos de espera hasta el primer token de un modelo (por defecto 60).</translation>
    </message>
    <message>
        <source>Requests to Ollama at once (default 2).</source>
        <translation>Peticiones simultáneas a Ollama (por defecto 2).</translation>
    </message>
    <message>
        <source>--models: unknown stage &apos;%1&apos; (use caption, rules, assess, report).</source>
        <translation>--models: etapa desconocida &apos;%1&apos; (use caption, rules, assess, report).</translation>
    </message>
    <message>
        <source>--models takes four models (B1,B2,B3,B4) or stage=model pairs.</source>
        <translation>--models admite cuatro modelos (B1,B2,B3,B4) o pares etapa=modelo.</translation>
    </message>
    <message>
        <source>--format must be formal, checklist or log.</source>
        <translation>--format debe ser formal, checklist o log.</translation>
    </message>
    <message>
        <source>--threshold takes a severity from 1 to 5.</source>
        <translation>--threshold admite una gravedad de 1 a 5.</translation>
    </message>
    <message>
        <source>--first-token-timeout takes a number of seconds from 1 to 3600 (an hour).</source>
        <translation>--first-token-timeout admite un número de segundos de 1 a 3600 (una hora).</translation>
    </message>
    <message>
        <source>--first-load-timeout takes a number of seconds from 1 to 3600 (an hour).</source>
        <translation>--first-load-timeout admite un número de segundos de 1 a 3600 (una hora).</translation>
    </message>
    <message>
        <source>Seconds to wait for the first token of a model&apos;s first request, while Ollama loads it (default 300).</source>
        <translation>Segundos de espera del primer token en la primera petición a cada modelo, mientras Ollama lo carga (por defecto 300).</translation>
    </message>
    <message>
        <source>Frames interrupted before their answer: %1; run the analysis again to finish them.</source>
        <translation>Fotogramas interrumpidos antes de su respuesta: %1; vuelva a ejecutar el análisis para terminarlos.</translation>
    </message>
    <message>
        <source>--in-flight takes a number from 1 to 16.</source>
        <translation>--in-flight admite un número de 1 a 16.</translation>
    </message>
    <message>
        <source>Run an inspection walk on the simulator and store its frames.</source>
        <translation>Hacer un recorrido de inspección en el simulador y guardar sus fotogramas.</translation>
    </message>
    <message>
        <source>Scene id (A, B, C, corridor) or a scene .json file.</source>
        <translation>Identificador de escena (A, B, C, corridor) o un archivo de escena .json.</translation>
    </message>
    <message>
        <source>New inspection folder (must be empty or absent).</source>
        <translation>Carpeta nueva de inspección (debe estar vacía o no existir).</translation>
    </message>
    <message>
        <source>Simulation seed (same seed, same mission).</source>
        <translation>Semilla de la simulación (misma semilla, misma misión).</translation>
    </message>
    <message>
        <source>Pace to this many times real time (0 = as fast as possible).</source>
        <translation>Ir a este múltiplo del tiempo real (0 = lo más rápido posible).</translation>
    </message>
    <message>
        <source>Camera frames per simulated second.</source>
        <translation>Fotogramas de cámara por segundo simulado.</translation>
    </message>
    <message>
        <source>Capture and store frames only; run no AI stage.</source>
        <translation>Solo capturar y guardar fotogramas; no ejecutar ninguna etapa de IA.</translation>
    </message>
    <message>
        <source>Also save every frame&apos;s JPEG into this folder, for a look.</source>
        <translation>Guardar también el JPEG de cada fotograma en esta carpeta, para echar un vistazo.</translation>
    </message>
    <message>
        <source>Stop after this many simulated seconds.</source>
        <translation>Parar tras estos segundos simulados.</translation>
    </message>
    <message>
        <source>Walk the route with the navigation stack (planner, controller, recovery) instead of the simple follower.</source>
        <translation>Recorrer la ruta con la navegación completa (planificador, controlador, recuperación) en lugar del seguidor simple.</translation>
    </message>
    <message>
        <source>With --nav: localize with SLAM on the LiDAR sweeps instead of the simulator&apos;s ground truth.</source>
        <translation>Con --nav: localizar con SLAM sobre los barridos del LiDAR en lugar de la verdad del simulador.</translation>
    </message>
    <message>
        <source>With --nav: localize with SLAM and plan on the map it builds as it walks instead of the scene&apos;s map.</source>
        <translation>Con --nav: localizar con SLAM y planificar sobre el mapa que construye al andar en lugar del mapa de la escena.</translation>
    </message>
    <message>
        <source>With --nav: run this mission file (JSON, see --save-mission) instead of the scene&apos;s route.</source>
        <translation>Con --nav: ejecutar este archivo de misión (JSON, vea --save-mission) en lugar de la ruta de la escena.</translation>
    </message>
    <message>
        <source>With --nav: walk to one goal instead of the route (x,y or x,y,yaw_deg in the scene frame).</source>
        <translation>Con --nav: ir a un objetivo en lugar de la ruta (x,y o x,y,rumbo_grados en el marco de la escena).</translation>
    </message>
    <message>
        <source>With --nav: write the mission that runs (the scene&apos;s route by default) to this JSON file, to edit and run again with --mission.</source>
        <translation>Con --nav: escribir la misión que se ejecuta (por defecto la ruta de la escena) en este archivo JSON, para editarla y volver a ejecutarla con --mission.</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: give the inspection folder with --out DIR. See --help.</source>
        <translation>sitewalk-cli mission: indique la carpeta de inspección con --out CARPETA. Vea --help.</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: --seed takes a whole number from 0 up.</source>
        <translation>sitewalk-cli mission: --seed admite un número entero desde 0.</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: --speedup takes a number from 0 (as fast as possible) to 1000 (times real time).</source>
        <translation>sitewalk-cli mission: --speedup admite un número de 0 (lo más rápido posible) a 1000 (veces el tiempo real).</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: --fps takes a rate above 0 and up to 30 frames per simulated second.</source>
        <translation>sitewalk-cli mission: --fps admite una frecuencia mayor que 0 y hasta 30 fotogramas por segundo simulado.</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: --max-seconds takes a number of simulated seconds above 0 and up to 86400 (a day).</source>
        <translation>sitewalk-cli mission: --max-seconds admite un número de segundos simulados mayor que 0 y hasta 86400 (un día).</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: --slam, --slam-map, --mission, --goal and --save-mission need --nav.</source>
        <translation>sitewalk-cli mission: --slam, --slam-map, --mission, --goal y --save-mission necesitan --nav.</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: give either --mission or --goal, not both.</source>
        <translation>sitewalk-cli mission: indique --mission o --goal, no ambos.</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: the mission file has no waypoints.</source>
        <translation>sitewalk-cli mission: el archivo de misión no tiene puntos de paso.</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: --goal wants x,y or x,y,yaw_deg (metres, degrees), e.g. --goal 9,3,90.</source>
        <translation>sitewalk-cli mission: --goal espera x,y o x,y,rumbo_grados (metros, grados), p. ej. --goal 9,3,90.</translation>
    </message>
    <message>
        <source>cannot create the snapshots folder:</source>
        <translation>no se puede crear la carpeta de instantáneas:</translation>
    </message>
    <message>
        <source>Inspection stored in</source>
        <translation>Inspección guardada en</translation>
    </message>
    <message>
        <source>frames</source>
        <translation>fotogramas</translation>
    </message>
    <message>
        <source>hazards seen (frames)</source>
        <translation>peligros vistos (fotogramas)</translation>
    </message>
    <message>
        <source>hazards never in view</source>
        <translation>peligros nunca a la vista</translation>
    </message>
    <message>
        <source>time: %1 s simulated in %2 s (%3x real time), %4 m walked, battery -%5 %</source>
        <translation>tiempo: %1 s simulados en %2 s (%3x el tiempo real), %4 m recorridos, batería -%5 %</translation>
    </message>
    <message>
        <source>waypoints reached</source>
        <translation>puntos de paso alcanzados</translation>
    </message>
    <message>
        <source>Navigation failed:</source>
        <translation>La navegación falló:</translation>
    </message>
    <message>
        <source>The route was not completed (time limit reached).</source>
        <translation>La ruta no se completó (se alcanzó el límite de tiempo).</translation>
    </message>
    <message>
        <source>replans</source>
        <translation>replanificaciones</translation>
    </message>
    <message>
        <source>recoveries</source>
        <translation>recuperaciones</translation>
    </message>
    <message>
        <source>localization lost</source>
        <translation>localización perdida</translation>
    </message>
    <message>
        <source>The footprint touched the scene first at</source>
        <translation>La huella del robot tocó la escena por primera vez en</translation>
    </message>
    <message>
        <source>control cycles in contact</source>
        <translation>ciclos de control en contacto</translation>
    </message>
    <message>
        <source>No collision: the footprint never touched the scene.</source>
        <translation>Sin colisiones: la huella del robot nunca tocó la escena.</translation>
    </message>
    <message>
        <source>SLAM pose error: RMS %1 m, max %2 m, final %3 m, yaw max %4 rad (%5 ms CPU per sweep)</source>
        <translation>Error de pose del SLAM: RMS %1 m, máx. %2 m, final %3 m, rumbo máx. %4 rad (%5 ms de CPU por barrido)</translation>
    </message>
    <message>
        <source>analysis</source>
        <translation>análisis</translation>
    </message>
    <message>
        <source>bad scene file:</source>
        <translation>archivo de escena incorrecto:</translation>
    </message>
    <message>
        <source>Connect to a Unitree Go2 over DDS, show its state and send a command.</source>
        <translation>Conectar con un Unitree Go2 por DDS, mostrar su estado y enviar una orden.</translation>
    </message>
    <message>
        <source>Network interface wired to the robot (e.g. enp3s0; lo for go2_twin).</source>
        <translation>Interfaz de red conectada al robot (p. ej. enp3s0; lo para go2_twin).</translation>
    </message>
    <message>
        <source>DDS domain id (the robot uses 0).</source>
        <translation>Identificador de dominio DDS (el robot usa 0).</translation>
    </message>
    <message>
        <source>How long to watch the robot (default 3).</source>
        <translation>Cuánto tiempo observar el robot (por defecto 3).</translation>
    </message>
    <message>
        <source>Send one command: stand-up, stand-down, balance-stand, recovery-stand, stop, damp.</source>
        <translation>Enviar una orden: stand-up, stand-down, balance-stand, recovery-stand, stop, damp.</translation>
    </message>
    <message>
        <source>PointCloud2 topic of the LiDAR (default rt/utlidar/cloud).</source>
        <translation>Tema PointCloud2 del LiDAR (por defecto rt/utlidar/cloud).</translation>
    </message>
    <message>
        <source>Camera frames per second to request (default 1; 0 off).</source>
        <translation>Fotogramas por segundo de cámara que pedir (por defecto 1; 0 desactivada).</translation>
    </message>
    <message>
        <source>sitewalk-cli go2: --camera-hz takes a rate from 0 (off) to 30.</source>
        <translation>sitewalk-cli go2: --camera-hz admite una frecuencia de 0 (apagada) a 30.</translation>
    </message>
    <message>
        <source>sitewalk-cli go2: --seconds takes 0-3600.</source>
        <translation>sitewalk-cli go2: --seconds admite 0-3600.</translation>
    </message>
    <message>
        <source>ALARM:</source>
        <translation>ALARMA:</translation>
    </message>
    <message>
        <source>unknown command</source>
        <translation>orden desconocida</translation>
    </message>
    <message>
        <source>done</source>
        <translation>hecho</translation>
    </message>
    <message>
        <source>mode %1, link %2, battery %3 % (%4 V), position %5 %6 %7 m, body height %8 m, error code %9</source>
        <translation>modo %1, enlace %2, batería %3 % (%4 V), posición %5 %6 %7 m, altura del cuerpo %8 m, código de error %9</translation>
    </message>
    <message>
        <source>last round trip %1 ms; state %2 Hz, LiDAR %3 Hz (%4 points), camera %5 fps, %6 malformed clouds</source>
        <translation>último viaje de ida y vuelta %1 ms; estado %2 Hz, LiDAR %3 Hz (%4 puntos), cámara %5 fps, %6 nubes mal formadas</translation>
    </message>
    <message>
        <source>last malformed cloud: %1</source>
        <translation>última nube mal formada: %1</translation>
    </message>
    <message>
        <source>&lt;name&gt;</source>
        <translation>&lt;nombre&gt;</translation>
    </message>
    <message>
        <source>sitewalk-cli: the benchmarks are now a program of their own (built with the sources, not installed): run &apos;sitewalk-bench %1&apos;.</source>
        <translation>sitewalk-cli: las pruebas de rendimiento son ahora un programa aparte (se compila con las fuentes, no se instala): ejecute &apos;sitewalk-bench %1&apos;.</translation>
    </message>
    <message>
        <source>Send an inspection&apos;s events, signed, to a URL: set, clear, status, send</source>
        <translation>Enviar los eventos de una inspección, firmados, a una URL: set, clear, status, send</translation>
    </message>
    <message>
        <source>Webhook secrets: %1</source>
        <translation>Secretos de webhook: %1</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nunca</translation>
    </message>
    <message>
        <source>Webhook: %1 (secret on this computer: %2)</source>
        <translation>Webhook: %1 (secreto en este equipo: %2)</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>sí</translation>
    </message>
    <message>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <source>Webhook: none set</source>
        <translation>Webhook: ninguno</translation>
    </message>
    <message>
        <source>  events: %1 waiting, %2 delivered, %3 failed, %4 held (recorded while no webhook was set)</source>
        <translation>  eventos: %1 en espera, %2 entregados, %3 fallidos, %4 retenidos (registrados mientras no había webhook)</translation>
    </message>
    <message>
        <source>  next try: %1</source>
        <translation>  próximo intento: %1</translation>
    </message>
    <message>
        <source>  last delivered: %1</source>
        <translation>  última entrega: %1</translation>
    </message>
    <message>
        <source>  last problem: %1</source>
        <translation>  último problema: %1</translation>
    </message>
    <message>
        <source>Send the inspection&apos;s events (report ready, a finding&apos;s status changed) to a URL, signed with a secret.</source>
        <translation>Enviar los eventos de la inspección (informe listo, cambio de estado de un hallazgo) a una URL, firmados con un secreto.</translation>
    </message>
    <message>
        <source>Where the events go: https://..., or http://127.0.0.1:PORT/... on this machine.</source>
        <translation>Adónde van los eventos: https://..., o http://127.0.0.1:PUERTO/... en esta máquina.</translation>
    </message>
    <message>
        <source>A file holding the secret the receiver checks the signature with (at least 16 characters). It is copied to your configuration folder, never into the inspection.</source>
        <translation>Un archivo con el secreto con el que el receptor comprueba la firma (al menos 16 caracteres). Se copia a su carpeta de configuración, nunca a la inspección.</translation>
    </message>
    <message>
        <source>Also send the events recorded before a webhook was set.</source>
        <translation>Enviar también los eventos registrados antes de configurar un webhook.</translation>
    </message>
    <message>
        <source>Allow plain http:// to another machine (the events travel unencrypted).</source>
        <translation>Permitir http:// sin cifrar a otra máquina (los eventos viajan sin cifrar).</translation>
    </message>
    <message>
        <source>sitewalk-cli webhook set: give the inspection folder, --url and --secret-file. See --help.</source>
        <translation>sitewalk-cli webhook set: indique la carpeta de la inspección, --url y --secret-file. Vea --help.</translation>
    </message>
    <message>
        <source>cannot read the secret file %1: %2</source>
        <translation>no se puede leer el archivo del secreto %1: %2</translation>
    </message>
    <message>
        <source>Webhook set: events of this inspection go to %1, signed with the secret (kept in %2).</source>
        <translation>Webhook configurado: los eventos de esta inspección van a %1, firmados con el secreto (guardado en %2).</translation>
    </message>
    <message>
        <source>They are sent while the console has the inspection open, or by &apos;sitewalk-cli webhook send&apos;.</source>
        <translation>Se envían mientras la consola tiene la inspección abierta, o con &apos;sitewalk-cli webhook send&apos;.</translation>
    </message>
    <message>
        <source>Stop sending the inspection&apos;s events; the waiting ones are kept, not sent.</source>
        <translation>Dejar de enviar los eventos de la inspección; los que esperan se guardan, sin enviar.</translation>
    </message>
    <message>
        <source>sitewalk-cli webhook clear: give one inspection folder. See --help.</source>
        <translation>sitewalk-cli webhook clear: indique una carpeta de inspección. Vea --help.</translation>
    </message>
    <message>
        <source>Webhook cleared: events are still recorded, and kept until a webhook is set.</source>
        <translation>Webhook quitado: los eventos se siguen registrando y se guardan hasta que se configure un webhook.</translation>
    </message>
    <message>
        <source>Show the inspection&apos;s webhook and how its events stand.</source>
        <translation>Mostrar el webhook de la inspección y el estado de sus eventos.</translation>
    </message>
    <message>
        <source>sitewalk-cli webhook status: give one inspection folder. See --help.</source>
        <translation>sitewalk-cli webhook status: indique una carpeta de inspección. Vea --help.</translation>
    </message>
    <message>
        <source>Send the inspection&apos;s waiting events now, trying again while --max-time lasts. Exit code 0: nothing is left waiting; 1: events are left (see &apos;webhook status&apos;).</source>
        <translation>Enviar ahora los eventos en espera de la inspección, reintentando mientras dure --max-time. Código de salida 0: no queda nada en espera; 1: quedan eventos (vea &apos;webhook status&apos;).</translation>
    </message>
    <message>
        <source>Stop after this many seconds (default 30).</source>
        <translation>Parar tras estos segundos (por omisión 30).</translation>
    </message>
    <message>
        <source>Give up one attempt after this many seconds (default 10).</source>
        <translation>Abandonar un intento tras estos segundos (por omisión 10).</translation>
    </message>
    <message>
        <source>Also send again the events the receiver refused before.</source>
        <translation>Enviar de nuevo también los eventos que el receptor rechazó antes.</translation>
    </message>
    <message>
        <source>sitewalk-cli webhook send: give one inspection folder. See --help.</source>
        <translation>sitewalk-cli webhook send: indique una carpeta de inspección. Vea --help.</translation>
    </message>
    <message>
        <source>sitewalk-cli webhook send: --max-time must be a number of seconds from 0.1 to 86400.</source>
        <translation>sitewalk-cli webhook send: --max-time debe ser un número de segundos de 0.1 a 86400.</translation>
    </message>
    <message>
        <source>sitewalk-cli webhook send: --timeout must be a number of seconds from 0.1 to 600.</source>
        <translation>sitewalk-cli webhook send: --timeout debe ser un número de segundos de 0.1 a 600.</translation>
    </message>
    <message>
        <source>no webhook is set for this inspection, so its events are kept, not sent (%1 of them). Set one with &apos;sitewalk-cli webhook set&apos;.</source>
        <translation>esta inspección no tiene webhook, así que sus eventos se guardan sin enviar (%1). Configure uno con &apos;sitewalk-cli webhook set&apos;.</translation>
    </message>
    <message>
        <source>Delivered %1, refused %2 in this run.</source>
        <translation>Entregados %1, rechazados %2 en esta ejecución.</translation>
    </message>
    <message>
        <source>Usage: sitewalk-cli webhook set|clear|status|send DIR [options]
  set DIR --url URL --secret-file FILE   send the inspection&apos;s events to URL
  clear DIR                              stop sending them
  status DIR [--json]                    how its events stand
  send DIR                               send the waiting events now
Run &apos;sitewalk-cli webhook &lt;action&gt; --help&apos; for an action&apos;s options.</source>
        <translation>Uso: sitewalk-cli webhook set|clear|status|send DIR [opciones]
  set DIR --url URL --secret-file ARCHIVO   enviar los eventos de la inspección a URL
  clear DIR                                 dejar de enviarlos
  status DIR [--json]                       el estado de sus eventos
  send DIR                                  enviar ahora los eventos en espera
Ejecute &apos;sitewalk-cli webhook &lt;acción&gt; --help&apos; para ver las opciones de una acción.</translation>
    </message>
    <message>
        <source>sitewalk-cli webhook: say set, clear, status or send, then the inspection folder. See &apos;sitewalk-cli webhook --help&apos;.</source>
        <translation>sitewalk-cli webhook: indique set, clear, status o send, y luego la carpeta de la inspección. Vea &apos;sitewalk-cli webhook --help&apos;.</translation>
    </message>
    <message>
        <source>Write a simulated walk as a SLAM sequence (KITTI-style scans and poses, TUM ground truth).</source>
        <translation>Escribe un recorrido simulado como secuencia SLAM (barridos y poses al estilo KITTI, verdad de terreno TUM).</translation>
    </message>
    <message>
        <source>New sequence folder (must be empty or absent).</source>
        <translation>Carpeta nueva para la secuencia (vacía o inexistente).</translation>
    </message>
    <message>
        <source>Simulation seed (same seed, same sequence).</source>
        <translation>Semilla de la simulación (misma semilla, misma secuencia).</translation>
    </message>
    <message>
        <source>LiDAR to simulate: l1 (the Go2&apos;s built-in Unitree L1) or 32beam; default: the scene&apos;s.</source>
        <translation>LiDAR que se simula: l1 (el Unitree L1 integrado del Go2) o 32beam; por omisión, el de la escena.</translation>
    </message>
    <message>
        <source>sitewalk-cli dataset: give the sequence folder with --out DIR. See --help.</source>
        <translation>sitewalk-cli dataset: indique la carpeta de la secuencia con --out CARPETA. Vea --help.</translation>
    </message>
    <message>
        <source>sitewalk-cli dataset: --seed takes a whole number from 0 up.</source>
        <translation>sitewalk-cli dataset: --seed admite un número entero desde 0.</translation>
    </message>
    <message>
        <source>sitewalk-cli dataset: --max-seconds takes a number of simulated seconds above 0 and up to 86400 (a day).</source>
        <translation>sitewalk-cli dataset: --max-seconds admite segundos simulados por encima de 0 y hasta 86400 (un día).</translation>
    </message>
    <message>
        <source>sitewalk-cli dataset: --lidar takes l1 or 32beam.</source>
        <translation>sitewalk-cli dataset: --lidar admite l1 o 32beam.</translation>
    </message>
    <message>
        <source>Wrote %1 scans of scene %2 (LiDAR %3, %4 m walked) to %5.</source>
        <translation>Escritos %1 barridos de la escena %2 (LiDAR %3, %4 m recorridos) en %5.</translation>
    </message>
    <message>
        <source>%1: ATE %2 m (aligned %3 m), RTE %4 % over %5 m segments, end drift %6 m, %7 scans processed</source>
        <translation>%1: ATE %2 m (alineado %3 m), RTE %4 % en tramos de %5 m, deriva final %6 m, %7 barridos procesados</translation>
    </message>
    <message>
        <source>Run SiteWalk&apos;s SLAM on a sequence (KITTI-style, or PCD files with TUM poses) and print ATE/RTE against its ground truth.</source>
        <translation>Ejecuta el SLAM de SiteWalk sobre una secuencia (al estilo KITTI, o archivos PCD con poses TUM) e imprime ATE/RTE frente a su verdad de terreno.</translation>
    </message>
    <message>
        <source>The sequence folder.</source>
        <translation>La carpeta de la secuencia.</translation>
    </message>
    <message>
        <source>Run on the LiDAR alone even when the sequence has the robot&apos;s odometry.</source>
        <translation>Usar solo el LiDAR aunque la secuencia traiga la odometría del robot.</translation>
    </message>
    <message>
        <source>Print the figures as JSON.</source>
        <translation>Imprimir las cifras como JSON.</translation>
    </message>
    <message>
        <source>sitewalk-cli slam: give one sequence folder, e.g. sitewalk-cli slam ./corridor. See --help.</source>
        <translation>sitewalk-cli slam: indique una carpeta de secuencia, p. ej. sitewalk-cli slam ./corridor. Vea --help.</translation>
    </message>
    <message>
        <source>%1: %2 scans, ground truth from %3</source>
        <translation>%1: %2 barridos, verdad de terreno de %3</translation>
    </message>
    <message>
        <source>LiDAR + odometry</source>
        <translation>LiDAR + odometría</translation>
    </message>
    <message>
        <source>LiDAR alone</source>
        <translation>Solo LiDAR</translation>
    </message>
    <message>
        <source>%1 is not a folder. Give the sequence&apos;s folder (the one holding velodyne/ and times.txt, or the PCD files).</source>
        <translation>%1 no es una carpeta. Indique la carpeta de la secuencia (la que contiene velodyne/ y times.txt, o los archivos PCD).</translation>
    </message>
    <message>
        <source>%1 holds no scans: a sequence has velodyne/*.bin files (KITTI) or *.pcd files.</source>
        <translation>%1 no contiene barridos: una secuencia tiene archivos velodyne/*.bin (KITTI) o archivos *.pcd.</translation>
    </message>
    <message>
        <source>The sequence has no %1; it is needed beside the scans.</source>
        <translation>La secuencia no tiene %1; hace falta junto a los barridos.</translation>
    </message>
    <message>
        <source>Cannot read %1: check that the file is there and readable.</source>
        <translation>No se puede leer %1: compruebe que el archivo existe y se puede leer.</translation>
    </message>
    <message>
        <source>%1 does not hold what it should: expected %2.</source>
        <translation>%1 no contiene lo que debe: se esperaba %2.</translation>
    </message>
    <message>
        <source>%1 holds a number that is not finite (NaN or infinity).</source>
        <translation>%1 contiene un número que no es finito (NaN o infinito).</translation>
    </message>
    <message>
        <source>%1 holds a value that is not finite (NaN or infinity) at point %2.</source>
        <translation>%1 contiene un valor que no es finito (NaN o infinito) en el punto %2.</translation>
    </message>
    <message>
        <source>%1 has the wrong size: a KITTI scan is 16 bytes per point (x, y, z, intensity as float32), and its point times 4 bytes per point.</source>
        <translation>%1 tiene un tamaño incorrecto: un barrido KITTI ocupa 16 bytes por punto (x, y, z, intensidad en float32) y sus tiempos por punto 4 bytes por punto.</translation>
    </message>
    <message>
        <source>%1 has %2 entries, not one per scan: check that it belongs to these scans.</source>
        <translation>%1 tiene %2 entradas, no una por barrido: compruebe que corresponde a estos barridos.</translation>
    </message>
    <message>
        <source>%1: the times must increase from line to line.</source>
        <translation>%1: los tiempos deben crecer de una línea a la siguiente.</translation>
    </message>
    <message>
        <source>%1 lies outside the sequence folder; every file of a sequence must be inside it.</source>
        <translation>%1 está fuera de la carpeta de la secuencia; todos los archivos de una secuencia deben estar dentro de ella.</translation>
    </message>
    <message>
        <source>%1 is not a SiteWalk sequence description: its field &apos;%2&apos; is missing or wrong.</source>
        <translation>%1 no es una descripción de secuencia de SiteWalk: su campo &apos;%2&apos; falta o es incorrecto.</translation>
    </message>
    <message>
        <source>%1 has no ground truth to measure against: add poses.txt (KITTI) or groundtruth.txt (TUM).</source>
        <translation>%1 no tiene verdad de terreno con la que medir: añada poses.txt (KITTI) o groundtruth.txt (TUM).</translation>
    </message>
    <message>
        <source>The PCD file %1 is not named by its time in seconds: rename the files, or add times.txt with one time per file in name order.</source>
        <translation>El archivo PCD %1 no lleva por nombre su tiempo en segundos: renombre los archivos o añada times.txt con un tiempo por archivo en el orden de los nombres.</translation>
    </message>
    <message>
        <source>%1 already exists and is not empty: give a new or empty folder.</source>
        <translation>%1 ya existe y no está vacía: indique una carpeta nueva o vacía.</translation>
    </message>
    <message>
        <source>Writing %1 failed: check the free space and that the folder is writable.</source>
        <translation>Falló la escritura de %1: compruebe el espacio libre y que se puede escribir en la carpeta.</translation>
    </message>
    <message>
        <source>Write a simulated walk as a SLAM sequence (KITTI-style, TUM poses)</source>
        <translation>Escribir un recorrido simulado como secuencia SLAM (estilo KITTI, poses TUM)</translation>
    </message>
    <message>
        <source>Run SLAM on a sequence (KITTI-style or PCD + TUM) and print ATE/RTE</source>
        <translation>Ejecutar SLAM sobre una secuencia (estilo KITTI o PCD + TUM) e imprimir ATE/RTE</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: --lidar takes l1 or 32beam.</source>
        <translation>sitewalk-cli mission: --lidar admite l1 o 32beam.</translation>
    </message>
    <message>
        <source>A later day of the scene: an overlay file that removes, moves or adds hazards and objects.</source>
        <translation>Un día posterior de la escena: un archivo de superposición que quita, mueve o añade peligros y objetos.</translation>
    </message>
    <message>
        <source>The site this walk visits: created from this mission if new, otherwise the walk localizes on its map and its findings go to the site&apos;s hazard register.</source>
        <translation>La obra que visita este recorrido: se crea con esta misión si es nueva; si no, el recorrido se localiza en su mapa y sus hallazgos pasan al registro de peligros de la obra.</translation>
    </message>
    <message>
        <source>With --site: start a new map instead of localizing on the site&apos;s (the visit is then in its own frame and not compared with the register).</source>
        <translation>Con --site: empezar un mapa nuevo en lugar de localizarse en el de la obra (la visita queda en su propio sistema de referencia y no se compara con el registro).</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: --new-map needs --site NAME.</source>
        <translation>sitewalk-cli mission: --new-map necesita --site NOMBRE.</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: site &quot;%1&quot; has no saved map to localize on; run with --new-map to map it.</source>
        <translation>sitewalk-cli mission: la obra &quot;%1&quot; no tiene un mapa guardado en el que localizarse; ejecute con --new-map para cartografiarla.</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: the site was not created: the walk saved no map (%1).</source>
        <translation>sitewalk-cli mission: la obra no se creó: el recorrido no guardó ningún mapa (%1).</translation>
    </message>
    <message>
        <source>Site &quot;%1&quot; created from this walk; its map is this walk&apos;s.</source>
        <translation>Obra &quot;%1&quot; creada con este recorrido; su mapa es el de este recorrido.</translation>
    </message>
    <message>
        <source>Site &quot;%1&quot;, visit %2: %3 new, %4 seen again, %5 not seen where they were, %6 not covered, %7 suppressed false alarms, %8 findings without a place</source>
        <translation>Obra &quot;%1&quot;, visita %2: %3 nuevos, %4 vistos de nuevo, %5 no vistos donde estaban, %6 no cubiertos, %7 falsas alarmas suprimidas, %8 hallazgos sin lugar</translation>
    </message>
    <message>
        <source>Site &quot;%1&quot;, visit %2: a new map, so the visit is in its own frame and its findings were not compared with the register.</source>
        <translation>Obra &quot;%1&quot;, visita %2: un mapa nuevo, así que la visita está en su propio sistema de referencia y sus hallazgos no se compararon con el registro.</translation>
    </message>
    <message>
        <source>The walk could not be placed on the map of site &quot;%1&quot; (%2): its poses are in its own frame and its findings were not compared with the register. Start the walk where the site&apos;s first walk started, or run it with --new-map to map the site again.</source>
        <translation>El recorrido no pudo situarse en el mapa de la obra &quot;%1&quot; (%2): sus poses están en su propio sistema de referencia y sus hallazgos no se compararon con el registro. Empiece el recorrido donde empezó el primero de la obra, o ejecútelo con --new-map para volver a cartografiarla.</translation>
    </message>
    <message>
        <source>Sites: %1</source>
        <translation>Obras: %1</translation>
    </message>
    <message>
        <source>sitewalk-cli site: there is no site named &quot;%1&quot;. See the sites with &apos;sitewalk-cli site list&apos;.</source>
        <translation>sitewalk-cli site: no hay ninguna obra llamada &quot;%1&quot;. Vea las obras con &apos;sitewalk-cli site list&apos;.</translation>
    </message>
    <message>
        <source>With create: the site&apos;s policy file.</source>
        <translation>Con create: el archivo de política de la obra.</translation>
    </message>
    <message>
        <source>With decide: who decides (default: the user&apos;s login name).</source>
        <translation>Con decide: quién decide (por defecto: el nombre de usuario).</translation>
    </message>
    <message>
        <source>No sites yet. Create one with &apos;sitewalk-cli site create NAME&apos; or &apos;sitewalk-cli mission --site NAME&apos;.</source>
        <translation>Todavía no hay obras. Cree una con &apos;sitewalk-cli site create NOMBRE&apos; o &apos;sitewalk-cli mission --site NOMBRE&apos;.</translation>
    </message>
    <message>
        <source>%1: %2 visits, %3 hazards in the register</source>
        <translation>%1: %2 visitas, %3 peligros en el registro</translation>
    </message>
    <message>
        <source>sitewalk-cli site %1: give the site&apos;s name.</source>
        <translation>sitewalk-cli site %1: indique el nombre de la obra.</translation>
    </message>
    <message>
        <source>Site &quot;%1&quot; created. Its first mission (&apos;sitewalk-cli mission --site &quot;%1&quot;&apos;) saves its map.</source>
        <translation>Obra &quot;%1&quot; creada. Su primera misión (&apos;sitewalk-cli mission --site &quot;%1&quot;&apos;) guarda su mapa.</translation>
    </message>
    <message>
        <source>Site: %1 (created %2)</source>
        <translation>Obra: %1 (creada %2)</translation>
    </message>
    <message>
        <source>No map yet: the first mission at the site saves it.</source>
        <translation>Todavía sin mapa: la primera misión en la obra lo guarda.</translation>
    </message>
    <message>
        <source>Map: %1</source>
        <translation>Mapa: %1</translation>
    </message>
    <message>
        <source>Policy: %1</source>
        <translation>Política: %1</translation>
    </message>
    <message>
        <source>Zone: %1 (%2 corners)</source>
        <translation>Zona: %1 (%2 vértices)</translation>
    </message>
    <message>
        <source>Route: %1</source>
        <translation>Ruta: %1</translation>
    </message>
    <message>
        <source>Visit %1, %2, in the site&apos;s frame: %3</source>
        <translation>Visita %1, %2, en el sistema de la obra: %3</translation>
    </message>
    <message>
        <source>Visit %1, %2, in its own frame: %3</source>
        <translation>Visita %1, %2, en su propio sistema: %3</translation>
    </message>
    <message>
        <source>sitewalk-cli site zone: give the site, the zone&apos;s name and at least 3 corners X,Y.</source>
        <translation>sitewalk-cli site zone: indique la obra, el nombre de la zona y al menos 3 vértices X,Y.</translation>
    </message>
    <message>
        <source>sitewalk-cli site zone: each corner is X,Y in metres (e.g. 0,0 5,0 5,4); at least 3.</source>
        <translation>sitewalk-cli site zone: cada vértice es X,Y en metros (p. ej. 0,0 5,0 5,4); al menos 3.</translation>
    </message>
    <message>
        <source>Zone &quot;%1&quot; added to site &quot;%2&quot;.</source>
        <translation>Zona &quot;%1&quot; añadida a la obra &quot;%2&quot;.</translation>
    </message>
    <message>
        <source>The register of &quot;%1&quot; is empty.</source>
        <translation>El registro de &quot;%1&quot; está vacío.</translation>
    </message>
    <message>
        <source>sitewalk-cli site decide: give the site, the hazard&apos;s number and resolved or false-alarm.</source>
        <translation>sitewalk-cli site decide: indique la obra, el número del peligro y resolved o false-alarm.</translation>
    </message>
    <message>
        <source>sitewalk-cli site decide: site &quot;%1&quot; has no hazard %2 (see &apos;sitewalk-cli site register&apos;).</source>
        <translation>sitewalk-cli site decide: la obra &quot;%1&quot; no tiene el peligro %2 (vea &apos;sitewalk-cli site register&apos;).</translation>
    </message>
    <message>
        <source>sitewalk-cli site decide: the decision is resolved or false-alarm.</source>
        <translation>sitewalk-cli site decide: la decisión es resolved o false-alarm.</translation>
    </message>
    <message>
        <source>sitewalk-cli site decide: say who decides with --who NAME.</source>
        <translation>sitewalk-cli site decide: indique quién decide con --who NOMBRE.</translation>
    </message>
    <message>
        <source>Hazard %1 of &quot;%2&quot; is now %3.</source>
        <translation>El peligro %1 de &quot;%2&quot; queda como %3.</translation>
    </message>
    <message>
        <source>Sites walked again and again: list, show, create, the hazard register, decisions</source>
        <translation>Obras recorridas una y otra vez: list, show, create, el registro de peligros, decisiones</translation>
    </message>
    <message>
        <source>sitewalk-cli mission: a visit of a known site localizes on the site&apos;s map and plans on the scene&apos;s; --slam-map plans on a map built from nothing as it walks. Run it with --slam, or with --new-map.</source>
        <translation>sitewalk-cli mission: una visita de una obra conocida se localiza en el mapa de la obra y planifica en el de la escena; --slam-map planifica en un mapa que se construye desde cero mientras camina. Ejecútela con --slam, o con --new-map.</translation>
    </message>
    <message>
        <source>Run a site&apos;s patrol on the simulator with a simulated clock: each run that falls due walks the patrol&apos;s route (localized on the site&apos;s map) or is skipped and logged when the robot is busy, lost or low on battery.</source>
        <translation>Ejecuta la ronda de una obra en el simulador con un reloj simulado: cada pasada que toca recorre la ruta de la ronda (localizada en el mapa de la obra) o se omite y se registra cuando el robot está ocupado, perdido o con poca batería.</translation>
    </message>
    <message>
        <source>The site&apos;s name.</source>
        <translation>El nombre de la obra.</translation>
    </message>
    <message>
        <source>The patrol (needed when the site has several).</source>
        <translation>La ronda (necesaria cuando la obra tiene varias).</translation>
    </message>
    <message>
        <source>Folder for the runs&apos; inspections (one folder per run inside).</source>
        <translation>Carpeta para las inspecciones de las pasadas (dentro, una carpeta por pasada).</translation>
    </message>
    <message>
        <source>Where the simulated clock starts, local time (default: now).</source>
        <translation>Dónde empieza el reloj simulado, hora local (por defecto: ahora).</translation>
    </message>
    <message>
        <source>Where it stops, local time (default: a day after --from).</source>
        <translation>Dónde se detiene, hora local (por defecto: un día después de --from).</translation>
    </message>
    <message>
        <source>Stop after this many walks (skipped runs do not count).</source>
        <translation>Parar tras este número de recorridos (las pasadas omitidas no cuentan).</translation>
    </message>
    <message>
        <source>The simulated battery at the start, percent; each walk uses what the simulator says.</source>
        <translation>La batería simulada al inicio, en porcentaje; cada recorrido gasta lo que dice el simulador.</translation>
    </message>
    <message>
        <source>Percent the simulated battery charges per hour between walks.</source>
        <translation>Porcentaje que la batería simulada se carga por hora entre recorridos.</translation>
    </message>
    <message>
        <source>The robot is busy with something else until this local time: runs due before are skipped.</source>
        <translation>El robot está ocupado con otra cosa hasta esta hora local: se omiten las pasadas que tocan antes.</translation>
    </message>
    <message>
        <source>A later day of the scene (an overlay file) for every walk.</source>
        <translation>Un día posterior de la escena (un archivo de superposición) para cada recorrido.</translation>
    </message>
    <message>
        <source>Simulation seed of the first walk (the next ones add 1).</source>
        <translation>Semilla de la simulación del primer recorrido (los siguientes suman 1).</translation>
    </message>
    <message>
        <source>Stop a walk after this many simulated seconds.</source>
        <translation>Detener un recorrido tras este número de segundos simulados.</translation>
    </message>
    <message>
        <source>Print the runs as JSON.</source>
        <translation>Mostrar las pasadas como JSON.</translation>
    </message>
    <message>
        <source>sitewalk-cli patrol: give the site&apos;s name (and the patrol&apos;s). See --help.</source>
        <translation>sitewalk-cli patrol: indique el nombre de la obra (y el de la ronda). Vea --help.</translation>
    </message>
    <message>
        <source>sitewalk-cli patrol: give the folder for the runs&apos; inspections with --out DIR.</source>
        <translation>sitewalk-cli patrol: indique la carpeta para las inspecciones de las pasadas con --out CARPETA.</translation>
    </message>
    <message>
        <source>sitewalk-cli patrol: --from takes a local time as 2026-12-14 07:00 (one that exists on that day).</source>
        <translation>sitewalk-cli patrol: --from admite una hora local como 2026-12-14 07:00 (que exista ese día).</translation>
    </message>
    <message>
        <source>sitewalk-cli patrol: --until takes a local time after --from, as 2026-12-14 18:00.</source>
        <translation>sitewalk-cli patrol: --until admite una hora local posterior a --from, como 2026-12-14 18:00.</translation>
    </message>
    <message>
        <source>sitewalk-cli patrol: --busy-until takes a local time as 2026-12-14 07:05.</source>
        <translation>sitewalk-cli patrol: --busy-until admite una hora local como 2026-12-14 07:05.</translation>
    </message>
    <message>
        <source>sitewalk-cli patrol: --runs takes a whole number from 1 to 1000.</source>
        <translation>sitewalk-cli patrol: --runs admite un número entero de 1 a 1000.</translation>
    </message>
    <message>
        <source>sitewalk-cli patrol: --battery takes a percent from 0 to 100, --charge-per-hour a percent per hour from 0.</source>
        <translation>sitewalk-cli patrol: --battery admite un porcentaje de 0 a 100, y --charge-per-hour un porcentaje por hora desde 0.</translation>
    </message>
    <message>
        <source>sitewalk-cli patrol: --fps takes a rate above 0 and up to 30, --max-seconds a number above 0 up to 86400.</source>
        <translation>sitewalk-cli patrol: --fps admite una frecuencia mayor que 0 y hasta 30, y --max-seconds un número mayor que 0 y hasta 86400.</translation>
    </message>
    <message>
        <source>sitewalk-cli patrol: --seed takes a whole number from 0 up.</source>
        <translation>sitewalk-cli patrol: --seed admite un número entero desde 0.</translation>
    </message>
    <message>
        <source>sitewalk-cli patrol: there is no site named &quot;%1&quot;. See the sites with &apos;sitewalk-cli site list&apos;.</source>
        <translation>sitewalk-cli patrol: no hay ninguna obra llamada &quot;%1&quot;. Vea las obras con &apos;sitewalk-cli site list&apos;.</translation>
    </message>
    <message>
        <source>sitewalk-cli patrol: site &quot;%1&quot; has no patrol. Add one with &apos;sitewalk-cli site patrol&apos;.</source>
        <translation>sitewalk-cli patrol: la obra &quot;%1&quot; no tiene ninguna ronda. Añada una con &apos;sitewalk-cli site patrol&apos;.</translation>
    </message>
    <message>
        <source>sitewalk-cli patrol: name the patrol of site &quot;%1&quot; to run (see &apos;sitewalk-cli site show&apos;).</source>
        <translation>sitewalk-cli patrol: indique qué ronda de la obra &quot;%1&quot; ejecutar (vea &apos;sitewalk-cli site show&apos;).</translation>
    </message>
    <message>
        <source>%1  %2 (battery %3 %)</source>
        <translation>%1  %2 (batería %3 %)</translation>
    </message>
    <message>
        <source>%1  walking route %2 (battery %3 %) into %4</source>
        <translation>%1  recorriendo la ruta %2 (batería %3 %) en %4</translation>
    </message>
    <message>
        <source>sitewalk-cli patrol: the first walk saved no map for the site (%1); the patrol stops.</source>
        <translation>sitewalk-cli patrol: el primer recorrido no guardó ningún mapa para la obra (%1); la ronda se detiene.</translation>
    </message>
    <message>
        <source>visit %1, %2: %3 new, %4 seen again, %5 not seen where they were, %6 not covered</source>
        <translation>visita %1, %2: %3 nuevos, %4 vistos de nuevo, %5 no vistos donde estaban, %6 no cubiertos</translation>
    </message>
    <message>
        <source>The walk could not localize on the site&apos;s map: the robot is lost, and the next runs are skipped. Start it where the site&apos;s first walk started.</source>
        <translation>El recorrido no pudo localizarse en el mapa de la obra: el robot está perdido y se omiten las próximas pasadas. Colóquelo donde empezó el primer recorrido de la obra.</translation>
    </message>
    <message>
        <source>%1 walks of patrol &quot;%2&quot; on the simulated clock; next run %3.</source>
        <translation>%1 recorridos de la ronda &quot;%2&quot; con el reloj simulado; próxima pasada %3.</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguna</translation>
    </message>
    <message>
        <source>No walk ran between %1 and %2.</source>
        <translation>No se hizo ningún recorrido entre %1 y %2.</translation>
    </message>
    <message>
        <source>Sites walked again and again. Actions:
  list                        the sites
  show NAME                   a site&apos;s map, zones, routes and visits
  create NAME                 a new site (a first &apos;mission --site NAME&apos; creates it too)
  zone NAME ZONE X,Y X,Y X,Y  name an area on the floor plan (site map frame, metres)
  route NAME ROUTE --mission FILE   a route of the site (a mission file, see &apos;mission --save-mission&apos;)
  patrol NAME PATROL --route ROUTE --every 10m --window &quot;mon-fri 07:00-17:00&quot; [--min-battery 30]
                              run a route on a schedule (see &apos;sitewalk-cli patrol&apos;)
  register NAME               the site&apos;s hazard register
  decide NAME HAZARD resolved|false-alarm   the inspector&apos;s decision on a register hazard</source>
        <translation>Obras que se recorren una y otra vez. Acciones:
  list                        las obras
  show NOMBRE                 el mapa, las zonas, las rutas y las visitas de una obra
  create NOMBRE               una obra nueva (también la crea una primera &apos;mission --site NOMBRE&apos;)
  zone NOMBRE ZONA X,Y X,Y X,Y  nombra un área del plano (marco del mapa de la obra, metros)
  route NOMBRE RUTA --mission ARCHIVO   una ruta de la obra (un archivo de misión, vea &apos;mission --save-mission&apos;)
  patrol NOMBRE RONDA --route RUTA --every 10m --window &quot;mon-fri 07:00-17:00&quot; [--min-battery 30]
                              recorre una ruta según un horario (vea &apos;sitewalk-cli patrol&apos;)
  register NOMBRE             el registro de peligros de la obra
  decide NOMBRE PELIGRO resolved|false-alarm   la decisión del inspector sobre un peligro del registro</translation>
    </message>
    <message>
        <source>With route: the route&apos;s mission file (JSON).</source>
        <translation>Con route: el archivo de misión de la ruta (JSON).</translation>
    </message>
    <message>
        <source>With patrol: the site&apos;s route the patrol walks.</source>
        <translation>Con patrol: la ruta de la obra que recorre la ronda.</translation>
    </message>
    <message>
        <source>With patrol: how often it runs inside its windows: minutes (10m) or hours (2h).</source>
        <translation>Con patrol: cada cuánto se ejecuta dentro de sus franjas: minutos (10m) u horas (2h).</translation>
    </message>
    <message>
        <source>With patrol: a daily window, e.g. &quot;mon-fri 07:00-17:00&quot; or &quot;daily 00:00-24:00&quot; (local time; give several for several).</source>
        <translation>Con patrol: una franja diaria, p. ej. &quot;mon-fri 07:00-17:00&quot; o &quot;daily 00:00-24:00&quot; (hora local; indique varias para varias).</translation>
    </message>
    <message>
        <source>With patrol: skip a run when the battery is at or below this percent (default 0).</source>
        <translation>Con patrol: omitir una pasada cuando la batería esté en este porcentaje o por debajo (por defecto 0).</translation>
    </message>
    <message>
        <source>list, show, create, zone, route, patrol, register or decide</source>
        <translation>list, show, create, zone, route, patrol, register o decide</translation>
    </message>
    <message>
        <source>sitewalk-cli site: say what to do: list, show, create, zone, route, patrol, register or decide. See --help.</source>
        <translation>sitewalk-cli site: diga qué hacer: list, show, create, zone, route, patrol, register o decide. Vea --help.</translation>
    </message>
    <message>
        <source>Patrol: %1, route %2, %3; %4 runs logged; next run %5</source>
        <translation>Ronda: %1, ruta %2, %3; %4 pasadas registradas; próxima pasada %5</translation>
    </message>
    <message>
        <source>sitewalk-cli site route: give the site, the route&apos;s name and --mission FILE.</source>
        <translation>sitewalk-cli site route: indique la obra, el nombre de la ruta y --mission ARCHIVO.</translation>
    </message>
    <message>
        <source>sitewalk-cli site route: the mission file has no waypoints.</source>
        <translation>sitewalk-cli site route: el archivo de misión no tiene puntos de paso.</translation>
    </message>
    <message>
        <source>sitewalk-cli site route: cannot read %1.</source>
        <translation>sitewalk-cli site route: no se puede leer %1.</translation>
    </message>
    <message>
        <source>sitewalk-cli site route: site &quot;%1&quot; already has a route named &quot;%2&quot;.</source>
        <translation>sitewalk-cli site route: la obra &quot;%1&quot; ya tiene una ruta llamada &quot;%2&quot;.</translation>
    </message>
    <message>
        <source>Route &quot;%1&quot; added to site &quot;%2&quot;.</source>
        <translation>Ruta &quot;%1&quot; añadida a la obra &quot;%2&quot;.</translation>
    </message>
    <message>
        <source>sitewalk-cli site patrol: give the site, the patrol&apos;s name, --route ROUTE, --every PERIOD and at least one --window &quot;DAYS HH:MM-HH:MM&quot;.</source>
        <translation>sitewalk-cli site patrol: indique la obra, el nombre de la ronda, --route RUTA, --every PERIODO y al menos una --window &quot;DÍAS HH:MM-HH:MM&quot;.</translation>
    </message>
    <message>
        <source>sitewalk-cli site patrol: site &quot;%1&quot; has no route named &quot;%2&quot; (add one with &apos;sitewalk-cli site route&apos;).</source>
        <translation>sitewalk-cli site patrol: la obra &quot;%1&quot; no tiene ninguna ruta llamada &quot;%2&quot; (añada una con &apos;sitewalk-cli site route&apos;).</translation>
    </message>
    <message>
        <source>sitewalk-cli site patrol: --every takes minutes (10m) or hours (2h), up to 24 hours.</source>
        <translation>sitewalk-cli site patrol: --every admite minutos (10m) u horas (2h), hasta 24 horas.</translation>
    </message>
    <message>
        <source>sitewalk-cli site patrol: the window &quot;%1&quot; is not DAYS HH:MM-HH:MM (days: mon-fri, sat,sun, daily; the end later than the start).</source>
        <translation>sitewalk-cli site patrol: la franja &quot;%1&quot; no es DÍAS HH:MM-HH:MM (días: mon-fri, sat,sun, daily; el final después del inicio).</translation>
    </message>
    <message>
        <source>sitewalk-cli site patrol: --min-battery takes a percent from 0 to 99.</source>
        <translation>sitewalk-cli site patrol: --min-battery admite un porcentaje de 0 a 99.</translation>
    </message>
    <message>
        <source>Patrol &quot;%1&quot; of site &quot;%2&quot;: route %3, %4. Next run: %5. Run it on the simulator with &apos;sitewalk-cli patrol &quot;%2&quot;&apos;.</source>
        <translation>Ronda &quot;%1&quot; de la obra &quot;%2&quot;: ruta %3, %4. Próxima pasada: %5. Ejecútela en el simulador con &apos;sitewalk-cli patrol &quot;%2&quot;&apos;.</translation>
    </message>
    <message>
        <source>sitewalk-cli site: unknown action &quot;%1&quot; (use list, show, create, zone, route, patrol, register or decide).</source>
        <translation>sitewalk-cli site: acción desconocida &quot;%1&quot; (use list, show, create, zone, route, patrol, register o decide).</translation>
    </message>
    <message>
        <source>Run a site&apos;s patrol schedule on the simulator with a simulated clock</source>
        <translation>Ejecutar el horario de la ronda de una obra en el simulador con un reloj simulado</translation>
    </message>
</context>
<context>
    <name>sitewalk::runtime::Site</name>
    <message>
        <source>new</source>
        <translation>nuevo</translation>
    </message>
    <message>
        <source>seen again</source>
        <translation>visto de nuevo</translation>
    </message>
    <message>
        <source>not seen where it was</source>
        <translation>no visto donde estaba</translation>
    </message>
    <message>
        <source>not covered by this visit</source>
        <translation>no cubierto en esta visita</translation>
    </message>
    <message>
        <source>No visit of this site has been compared with its register yet.</source>
        <translation>Todavía no se ha comparado ninguna visita de esta obra con su registro.</translation>
    </message>
    <message>
        <source>%1 new, %2 still open, %3 not seen where they were, %4 not covered</source>
        <translation>%1 nuevos, %2 siguen abiertos, %3 no vistos donde estaban, %4 no cubiertos</translation>
    </message>
    <message>
        <source>, %1 resolved since %2</source>
        <translation>, %1 resueltos desde el %2</translation>
    </message>
    <message>
        <source>#%1 %2 at (%3, %4): %5, seen on %6 visits since %7</source>
        <translation>#%1 %2 en (%3, %4): %5, visto en %6 visitas desde %7</translation>
    </message>
    <message>
        <source> in %1</source>
        <translation> en %1</translation>
    </message>
    <message>
        <source> [resolved]</source>
        <translation> [resuelto]</translation>
    </message>
    <message>
        <source> [false alarm]</source>
        <translation> [falsa alarma]</translation>
    </message>
    <message>
        <source>ran</source>
        <translation>hecha</translation>
    </message>
    <message>
        <source>ran but did not finish the route</source>
        <translation>hecha, pero sin terminar la ruta</translation>
    </message>
    <message>
        <source>skipped: the robot was busy</source>
        <translation>omitida: el robot estaba ocupado</translation>
    </message>
    <message>
        <source>skipped: the robot was lost (not localized on the site&apos;s map)</source>
        <translation>omitida: el robot estaba perdido (sin localizar en el mapa de la obra)</translation>
    </message>
    <message>
        <source>skipped: the battery was too low</source>
        <translation>omitida: la batería estaba demasiado baja</translation>
    </message>
    <message>
        <source>every %1 h</source>
        <translation>cada %1 h</translation>
    </message>
    <message>
        <source>every %1 min</source>
        <translation>cada %1 min</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <source>%1, when the battery is above %2 %</source>
        <translation>%1, cuando la batería supera el %2 %</translation>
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
    <name>sitewalk::ai::serving::Servers</name>
    <message>
        <source>The servers file %1 is not valid JSON.</source>
        <translation>El archivo de servidores %1 no es JSON válido.</translation>
    </message>
    <message>
        <source>The servers file %1 is larger than 1 MB; it should list a few servers.</source>
        <translation>El archivo de servidores %1 ocupa más de 1 MB; debería enumerar unos pocos servidores.</translation>
    </message>
    <message>
        <source>Cannot read the servers file %1; check the path.</source>
        <translation>No se puede leer el archivo de servidores %1; compruebe la ruta.</translation>
    </message>
    <message>
        <source>The stage &quot;%1&quot; names &quot;%2&quot;, which is not a server in the file.</source>
        <translation>La etapa &quot;%1&quot; nombra &quot;%2&quot;, que no es un servidor del archivo.</translation>
    </message>
    <message>
        <source>The stage &quot;%1&quot; needs a list of one or more server names.</source>
        <translation>La etapa &quot;%1&quot; necesita una lista de uno o más nombres de servidor.</translation>
    </message>
    <message>
        <source>&quot;stages&quot; names &quot;%1&quot;; the stages are caption, rules, assess, report and embed.</source>
        <translation>&quot;stages&quot; nombra &quot;%1&quot;; las etapas son caption, rules, assess, report y embed.</translation>
    </message>
    <message>
        <source>&quot;stages&quot; in the servers file must map a stage to a list of server names.</source>
        <translation>&quot;stages&quot; en el archivo de servidores debe asignar a cada etapa una lista de nombres de servidor.</translation>
    </message>
    <message>
        <source>The capacity of &quot;%1&quot; must be a whole number from 1 to %2 (the requests it serves at once).</source>
        <translation>La capacidad de &quot;%1&quot; debe ser un número entero de 1 a %2 (las peticiones que atiende a la vez).</translation>
    </message>
    <message>
        <source>The server &quot;%1&quot; has protocol &quot;%2&quot;; use &quot;ollama&quot; (Ollama) or &quot;openai&quot; (vLLM, llama.cpp, LM Studio, TGI).</source>
        <translation>El servidor &quot;%1&quot; tiene el protocolo &quot;%2&quot;; use &quot;ollama&quot; (Ollama) u &quot;openai&quot; (vLLM, llama.cpp, LM Studio, TGI).</translation>
    </message>
    <message>
        <source>The url of &quot;%1&quot; holds a password; leave it out and keep the key with: sitewalk-cli servers key %1 --from-file FILE</source>
        <translation>La url de &quot;%1&quot; contiene una contraseña; quítela y guarde la clave con: sitewalk-cli servers key %1 --from-file ARCHIVO</translation>
    </message>
    <message>
        <source>The server &quot;%1&quot; needs a &quot;url&quot; such as http://127.0.0.1:11434 or https://gpu.example:8000.</source>
        <translation>El servidor &quot;%1&quot; necesita una &quot;url&quot; como http://127.0.0.1:11434 o https://gpu.example:8000.</translation>
    </message>
    <message>
        <source>Two servers are named &quot;%1&quot;; give each its own name.</source>
        <translation>Dos servidores se llaman &quot;%1&quot;; dé a cada uno su propio nombre.</translation>
    </message>
    <message>
        <source>%1 needs a &quot;name&quot; of 1 to 64 letters, digits, dots, dashes or underscores (it names the server in messages and its key file).</source>
        <translation>%1 necesita un &quot;name&quot; de 1 a 64 letras, dígitos, puntos, guiones o guiones bajos (nombra al servidor en los mensajes y a su archivo de clave).</translation>
    </message>
    <message>
        <source>%1 has &quot;%2&quot;: API keys do not go into the servers file. Remove it and keep the key with: sitewalk-cli servers key NAME --from-file FILE</source>
        <translation>%1 tiene &quot;%2&quot;: las claves de API no van en el archivo de servidores. Quítela y guarde la clave con: sitewalk-cli servers key NOMBRE --from-file ARCHIVO</translation>
    </message>
    <message>
        <source>%1 is not an object with a name and a url.</source>
        <translation>%1 no es un objeto con un nombre y una url.</translation>
    </message>
    <message>
        <source>Server %1 in the servers file</source>
        <translation>El servidor %1 del archivo de servidores</translation>
    </message>
    <message>
        <source>The servers file needs a &quot;servers&quot; list with at least one server.</source>
        <translation>El archivo de servidores necesita una lista &quot;servers&quot; con al menos un servidor.</translation>
    </message>
</context>
</TS>
