<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>sitewalk::bench</name>
    <message>
        <source>Report export time and size per format on a synthetic inspection, and the JSON round trip.</source>
        <translation>Tiempo y tamaño de la exportación del informe en cada formato sobre una inspección sintética, y la ida y vuelta en JSON.</translation>
    </message>
    <message>
        <source>Frames in the synthetic inspection (default 200).</source>
        <translation>Fotogramas de la inspección sintética (por defecto 200).</translation>
    </message>
    <message>
        <source>Print JSON.</source>
        <translation>Mostrar en JSON.</translation>
    </message>
    <message>
        <source>PointCloud2 decoding speed for the Go2&apos;s LiDAR layouts.</source>
        <translation>Velocidad de decodificación de PointCloud2 para los formatos del LiDAR del Go2.</translation>
    </message>
    <message>
        <source>Points per sweep (default 30000).</source>
        <translation>Puntos por barrido (por defecto 30000).</translation>
    </message>
    <message>
        <source>sitewalk-bench go2: --points takes 1-4000000.</source>
        <translation>sitewalk-bench go2: --points admite de 1 a 4000000.</translation>
    </message>
    <message>
        <source>Per-frame overhead of the AI pipeline (model time excluded) and throughput.</source>
        <translation>Sobrecoste por fotograma de la cadena de IA (sin el tiempo del modelo) y rendimiento.</translation>
    </message>
    <message>
        <source>Frames per run (default 30).</source>
        <translation>Fotogramas por ejecución (por defecto 30).</translation>
    </message>
    <message>
        <source>Requests in flight to try, comma-separated (default 1,2,4).</source>
        <translation>Peticiones simultáneas a probar, separadas por comas (por defecto 1,2,4).</translation>
    </message>
    <message>
        <source>Simulated model time per request on the fake server (default 40).</source>
        <translation>Tiempo de modelo simulado por petición en el servidor de prueba (por defecto 40).</translation>
    </message>
    <message>
        <source>Use this running server instead of starting the fake one.</source>
        <translation>Usar este servidor en marcha en lugar de arrancar el de prueba.</translation>
    </message>
    <message>
        <source>sitewalk-bench pipeline: fake-ollama not found; build it (target fake-ollama), set SITEWALK_FAKE_OLLAMA, or pass --endpoint.</source>
        <translation>sitewalk-bench pipeline: no se encuentra fake-ollama; compílelo (objetivo fake-ollama), defina SITEWALK_FAKE_OLLAMA o indique --endpoint.</translation>
    </message>
    <message>
        <source>Pools of this many fake servers to try, comma-separated (default 1,2,4,8; &quot;none&quot; skips them).</source>
        <translation>Grupos de este número de servidores de prueba, separados por comas (por defecto 1,2,4,8; &quot;none&quot; los omite).</translation>
    </message>
    <message>
        <source>Frames per pool run (default 24).</source>
        <translation>Fotogramas por ejecución con un grupo de servidores (por defecto 24).</translation>
    </message>
    <message>
        <source>Model time per call on each pooled fake server (default 500).</source>
        <translation>Tiempo del modelo por llamada en cada servidor de prueba del grupo (por defecto 500).</translation>
    </message>
    <message>
        <source>Servers of the run that kills one mid-way (default 4; 0 skips it).</source>
        <translation>Servidores de la ejecución en la que se detiene uno a mitad (por defecto 4; 0 la omite).</translation>
    </message>
    <message>
        <source>Pool of fake servers, one slot and %1 ms per call each (goal: 4 servers &gt;= 3.6x, 8 &gt;= 7x, overhead &lt;= 5 ms per frame):</source>
        <translation>Grupo de servidores de prueba, cada uno con una plaza y %1 ms por llamada (objetivo: 4 servidores &gt;= 3,6x, 8 &gt;= 7x, coste propio &lt;= 5 ms por fotograma):</translation>
    </message>
    <message>
        <source>  %1 server(s): %2 frames per minute, %3x, our own CPU time %4 ms per frame</source>
        <translation>  %1 servidor(es): %2 fotogramas por minuto, %3x, tiempo de CPU propio %4 ms por fotograma</translation>
    </message>
    <message>
        <source>One of %1 servers killed after %2 frames: %3 of %4 frames have their verdict (%5 lost).</source>
        <translation>Uno de %1 servidores detenido tras %2 fotogramas: %3 de %4 fotogramas tienen su veredicto (%5 perdidos).</translation>
    </message>
    <message>
        <source>frames lost when a server died: %1</source>
        <translation>fotogramas perdidos al caer un servidor: %1</translation>
    </message>
    <message>
        <source>could not start %1</source>
        <translation>no se pudo arrancar %1</translation>
    </message>
    <message>
        <source>Pipeline overhead: %1 ms per frame (goal &lt;= 5 ms), %2 frames.</source>
        <translation>Sobrecoste de la cadena: %1 ms por fotograma (objetivo &lt;= 5 ms), %2 fotogramas.</translation>
    </message>
    <message>
        <source>Global planner time, corner to corner, on random grids at 5 cm.</source>
        <translation>Tiempo del planificador global, de esquina a esquina, en mallas aleatorias de 5 cm.</translation>
    </message>
    <message>
        <source>Maps planned per size and algorithm (default 15).</source>
        <translation>Mapas planificados por tamaño y algoritmo (por defecto 15).</translation>
    </message>
    <message>
        <source>Fraction of cells that are obstacles (default 0.15).</source>
        <translation>Fracción de celdas que son obstáculos (por defecto 0.15).</translation>
    </message>
    <message>
        <source>Times in ms per plan. The 30 ms goal is checked on the CPU median (thread CPU time); the wall clock also counts other processes on a shared machine.</source>
        <translation>Tiempos en ms por plan. El objetivo de 30 ms se comprueba sobre la mediana de CPU (tiempo de CPU del hilo); el tiempo real también cuenta otros procesos en una máquina compartida.</translation>
    </message>
    <message>
        <source>Recall@k and latency of regulation retrieval on the labelled query set.</source>
        <translation>Recall@k y latencia de la búsqueda de normativa en el conjunto de consultas etiquetado.</translation>
    </message>
    <message>
        <source>The query set (default regulations/queries/hazard_queries.json).</source>
        <translation>El conjunto de consultas (por defecto regulations/queries/hazard_queries.json).</translation>
    </message>
    <message>
        <source>Clauses retrieved per query (default 5).</source>
        <translation>Cláusulas recuperadas por consulta (por defecto 5).</translation>
    </message>
    <message>
        <source>Runs of each query for the latency figures (default 50).</source>
        <translation>Ejecuciones de cada consulta para las cifras de latencia (por defecto 50).</translation>
    </message>
    <message>
        <source>Retrieval (%1) on %2 queries over %3 clauses:
</source>
        <translation>Búsqueda (%1) con %2 consultas sobre %3 cláusulas:
</translation>
    </message>
    <message>
        <source>VLM calls saved by frame selection on the simulated scenes, and hazard coverage.</source>
        <translation>Llamadas al VLM ahorradas por la selección de fotogramas en las escenas simuladas, y cobertura de peligros.</translation>
    </message>
    <message>
        <source>Comma-separated scene ids (default A,B,C).</source>
        <translation>Identificadores de escena separados por comas (por defecto A,B,C).</translation>
    </message>
    <message>
        <source>The fixed capture rate compared against (default 1).</source>
        <translation>La frecuencia de captura fija con la que se compara (por defecto 1).</translation>
    </message>
    <message>
        <source>Camera image width in pixels (default 640).</source>
        <translation>Anchura de la imagen de la cámara en píxeles (por defecto 640).</translation>
    </message>
    <message>
        <source>Image change that makes a frame new (default 0.08).</source>
        <translation>Cambio de imagen a partir del cual un fotograma es nuevo (por defecto 0.08).</translation>
    </message>
    <message>
        <source>sitewalk-bench selection: --fps takes 0-30 and --width 64-4096.</source>
        <translation>sitewalk-bench selection: --fps admite 0-30 y --width 64-4096.</translation>
    </message>
    <message>
        <source>Simulator speed: LiDAR 10 Hz + camera 2 fps on one core.</source>
        <translation>Velocidad del simulador: LiDAR a 10 Hz + cámara a 2 fps en un núcleo.</translation>
    </message>
    <message>
        <source>Scene id or file (default A).</source>
        <translation>Identificador o archivo de la escena (por defecto A).</translation>
    </message>
    <message>
        <source>Simulated seconds per run (default 20).</source>
        <translation>Segundos simulados por ejecución (por defecto 20).</translation>
    </message>
    <message>
        <source>Usage: sitewalk-bench slam [--json] [--sequences A,B,C,corridor] [--max-seconds S] [--lidar-only] [--lidar-imu] [--odometry-only] [--no-gicp] [--trace] [--no-backend | --backend-only] [--backend-seconds S] [--long-minutes M] [--seed N] [--every-sweep] [--lidars 32beam,l1]</source>
        <translation>Uso: sitewalk-bench slam [--json] [--sequences A,B,C,corridor] [--max-seconds S] [--lidar-only] [--lidar-imu] [--odometry-only] [--no-gicp] [--trace] [--no-backend | --backend-only] [--backend-seconds S] [--long-minutes M] [--seed N] [--every-sweep] [--lidars 32beam,l1]</translation>
    </message>
    <message>
        <source>sitewalk-bench slam: unknown option &apos;%1&apos;.</source>
        <translation>sitewalk-bench slam: opción desconocida &apos;%1&apos;.</translation>
    </message>
    <message>
        <source>sitewalk-bench slam: %1 needs a value.</source>
        <translation>sitewalk-bench slam: %1 necesita un valor.</translation>
    </message>
    <message>
        <source>sitewalk-bench slam: %1 takes a number above 0, not &apos;%2&apos;.</source>
        <translation>sitewalk-bench slam: %1 necesita un número mayor que 0, no &apos;%2&apos;.</translation>
    </message>
    <message>
        <source>Recall@5 and latency of regulation retrieval (query set)</source>
        <translation>Recall@5 y latencia de la búsqueda de normativa (conjunto de consultas)</translation>
    </message>
    <message>
        <source>Frame selection on scenes A/B/C: VLM calls saved, hazards kept</source>
        <translation>Selección de fotogramas en las escenas A/B/C: llamadas al VLM ahorradas, peligros conservados</translation>
    </message>
    <message>
        <source>Global planner time (Dijkstra, A*) on 1000x1000 and 2000x2000 grids</source>
        <translation>Tiempo del planificador global (Dijkstra, A*) en mallas de 1000x1000 y 2000x2000</translation>
    </message>
    <message>
        <source>SLAM accuracy and cost on the simulator sequences, PCL GICP as baseline</source>
        <translation>Precisión y coste del SLAM en las secuencias del simulador, con GICP de PCL como referencia</translation>
    </message>
    <message>
        <source>AI pipeline overhead per frame and throughput (fake Ollama)</source>
        <translation>Sobrecoste por fotograma y rendimiento de la cadena de IA (Ollama de prueba)</translation>
    </message>
    <message>
        <source>Simulator speed: LiDAR 10 Hz + camera 2 fps on one core (sim s per wall s)</source>
        <translation>Velocidad del simulador: LiDAR a 10 Hz + cámara a 2 fps en un núcleo (s simulados por s reales)</translation>
    </message>
    <message>
        <source>Report export time and size (PDF, HTML, JSON ...) and the JSON round trip</source>
        <translation>Tiempo y tamaño de la exportación del informe (PDF, HTML, JSON ...) y la ida y vuelta en JSON</translation>
    </message>
    <message>
        <source>PointCloud2 decoding speed for the Go2 LiDAR layouts (30k-point sweeps)</source>
        <translation>Velocidad de decodificación de PointCloud2 para los formatos del LiDAR del Go2 (barridos de 30k puntos)</translation>
    </message>
    <message>
        <source>Usage: sitewalk-bench &lt;name&gt; [--json] [options]</source>
        <translation>Uso: sitewalk-bench &lt;nombre&gt; [--json] [opciones]</translation>
    </message>
    <message>
        <source>SiteWalk %1&apos;s benchmarks: each prints its figures, --json for machines.</source>
        <translation>Pruebas de rendimiento de SiteWalk %1: cada una muestra sus cifras, --json para máquinas.</translation>
    </message>
    <message>
        <source>Benchmarks:</source>
        <translation>Pruebas de rendimiento:</translation>
    </message>
    <message>
        <source>Run &apos;sitewalk-bench &lt;name&gt; --help&apos; for a benchmark&apos;s options.</source>
        <translation>Ejecute &apos;sitewalk-bench &lt;nombre&gt; --help&apos; para ver las opciones de una prueba.</translation>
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
        <source>sitewalk-bench: no benchmark named &apos;%1&apos;.</source>
        <translation>sitewalk-bench: no hay ninguna prueba llamada &apos;%1&apos;.</translation>
    </message>
    <message>
        <source>Run &apos;%1 --help&apos; for its options.</source>
        <translation>Ejecute &apos;%1 --help&apos; para ver sus opciones.</translation>
    </message>
    <message>
        <source>Scene whose walk measures B4&apos;s prompts (default A; &quot;none&quot; skips the B4 figures).</source>
        <translation>Escena cuyo recorrido mide los prompts de B4 (por defecto A; &quot;none&quot; omite las cifras de B4).</translation>
    </message>
    <message>
        <source>That walk repeated for this long, for B4&apos;s prompts on a long walk (default 30).</source>
        <translation>Ese recorrido repetido durante este tiempo, para los prompts de B4 en un recorrido largo (por defecto 30).</translation>
    </message>
    <message>
        <source>the walk was not analysed</source>
        <translation>el recorrido no se analizó</translation>
    </message>
    <message>
        <source>B4 on %1: %2 frames (%3 min), %4 calls, largest prompt %5 tokens of a %6-token context, %7 frame rows sampled out.</source>
        <translation>B4 en %1: %2 fotogramas (%3 min), %4 llamadas, el prompt más largo de %5 tokens en un contexto de %6 tokens, %7 filas de fotogramas omitidas en las muestras.</translation>
    </message>
    <message>
        <source>sitewalk-bench slam: --lidars takes 32beam, l1 or both (32beam,l1), not &apos;%1&apos;.</source>
        <translation>sitewalk-bench slam: --lidars admite 32beam, l1 o ambos (32beam,l1), no &apos;%1&apos;.</translation>
    </message>
</context>
</TS>
