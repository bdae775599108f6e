<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es">
<context>
    <name>talus::clinic</name>
    <message>
        <source>the foot on the platform is confirmed</source>
        <translation>el pie sobre la plataforma está confirmado</translation>
    </message>
    <message>
        <source>the foot is strapped</source>
        <translation>el pie está sujeto con las correas</translation>
    </message>
    <message>
        <source>the pain-free limits were confirmed today</source>
        <translation>los límites sin dolor se confirmaron hoy</translation>
    </message>
    <message>
        <source>the pain before the run is rated (0-10)</source>
        <translation>el dolor antes de la ejecución está valorado (0-10)</translation>
    </message>
    <message>
        <source>The pre-session checklist is not complete. Still to confirm: %1.</source>
        <translation>La lista de comprobación previa no está completa. Falta confirmar: %1.</translation>
    </message>
    <message>
        <source>The pain before the run must be from 0 to 10, not %1.</source>
        <translation>El dolor antes de la ejecución debe estar entre 0 y 10, no %1.</translation>
    </message>
    <message>
        <source>The pain before the run (%1/10) already reaches this patient&apos;s stop rule (%2): the session does not start.</source>
        <translation>El dolor antes de la ejecución (%1/10) ya alcanza la regla de parada de este paciente (%2): la sesión no empieza.</translation>
    </message>
    <message>
        <source>dorsiflexion</source>
        <translation>flexión dorsal</translation>
    </message>
    <message>
        <source>plantarflexion</source>
        <translation>flexión plantar</translation>
    </message>
    <message>
        <source>eversion</source>
        <translation>eversión</translation>
    </message>
    <message>
        <source>inversion</source>
        <translation>inversión</translation>
    </message>
    <message>
        <source>abduction</source>
        <translation>abducción</translation>
    </message>
    <message>
        <source>adduction</source>
        <translation>aducción</translation>
    </message>
    <message>
        <source>Held at the end of the clinical range: %1 %2°.</source>
        <translation>Detenido al final del rango clínico: %1 %2°.</translation>
    </message>
    <message>
        <source>Held: further this way the platform comes too close to a position where it loses control of the motion.</source>
        <translation>Detenido: más allá en este sentido la plataforma se acerca demasiado a una posición en la que pierde el control del movimiento.</translation>
    </message>
    <message>
        <source>Held: the platform&apos;s actuators or joints go no further this way.</source>
        <translation>Detenido: los actuadores o las articulaciones de la plataforma no van más allá en este sentido.</translation>
    </message>
</context>
<context>
    <name>talus::clinic::Clinic</name>
    <message>
        <source>The database %1 cannot be opened: %2</source>
        <translation>No se puede abrir la base de datos %1: %2</translation>
    </message>
    <message>
        <source>The database cannot change now: %1.</source>
        <translation>La base de datos no puede cambiar ahora: %1.</translation>
    </message>
    <message>
        <source>The device profile cannot change now: %1.</source>
        <translation>El perfil del dispositivo no puede cambiar ahora: %1.</translation>
    </message>
    <message>
        <source>The device profile %1 allows more than the shipped one, and no admin of this database has chosen it. Nothing moves until an admin applies a device profile in Settings.</source>
        <translation>El perfil del dispositivo %1 permite más que el de fábrica, y ningún administrador de esta base de datos lo ha elegido. Nada se mueve hasta que un administrador aplique un perfil del dispositivo en Configuración.</translation>
    </message>
</context>
<context>
    <name>talus::clinic::PlanDocument</name>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation>No se puede leer %1: %2</translation>
    </message>
    <message>
        <source>Start from template %1</source>
        <translation>Empezar desde la plantilla %1</translation>
    </message>
    <message>
        <source>The template %1 cannot be used: %2</source>
        <translation>No se puede usar la plantilla %1: %2</translation>
    </message>
    <message>
        <source>Open %1</source>
        <translation>Abrir %1</translation>
    </message>
    <message>
        <source>%1 cannot be opened: %2</source>
        <translation>No se puede abrir %1: %2</translation>
    </message>
    <message>
        <source>The plan cannot be saved yet: %1</source>
        <translation>El plan aún no se puede guardar: %1</translation>
    </message>
    <message>
        <source>The plan was not saved: %1</source>
        <translation>El plan no se guardó: %1</translation>
    </message>
    <message>
        <source>Plan %1 is not in the database.</source>
        <translation>El plan %1 no está en la base de datos.</translation>
    </message>
    <message>
        <source>The stored plan cannot be opened: %1</source>
        <translation>No se puede abrir el plan guardado: %1</translation>
    </message>
    <message>
        <source>%1 cannot be written: %2</source>
        <translation>No se puede escribir %1: %2</translation>
    </message>
</context>
<context>
    <name>talus::clinic::RunService</name>
    <message>
        <source>The device is busy: wait for it or press the emergency stop.</source>
        <translation>El dispositivo está ocupado: espere o pulse la parada de emergencia.</translation>
    </message>
    <message>
        <source>The plan cannot be played: %1</source>
        <translation>El plan no se puede reproducir: %1</translation>
    </message>
    <message>
        <source>The device cannot be used: %1</source>
        <translation>El dispositivo no se puede usar: %1</translation>
    </message>
    <message>
        <source>The run could not be opened in the database, so it does not start: %1</source>
        <translation>La ejecución no se pudo abrir en la base de datos, así que no empieza: %1</translation>
    </message>
    <message>
        <source>The device is busy.</source>
        <translation>El dispositivo está ocupado.</translation>
    </message>
    <message>
        <source>Homing did not start: %1</source>
        <translation>La búsqueda del origen no empezó: %1</translation>
    </message>
    <message>
        <source>emergency stop pressed during homing</source>
        <translation>se pulsó la parada de emergencia durante la búsqueda del origen</translation>
    </message>
    <message>
        <source>a run is in progress (it logs into this database and moves with this device profile); stop it or let it finish first</source>
        <translation>hay una ejecución en curso (se registra en esta base de datos y se mueve con este perfil del dispositivo); deténgala o deje que termine primero</translation>
    </message>
    <message>
        <source>the device is homing with this device profile; wait for it to finish, or press the emergency stop, first</source>
        <translation>el dispositivo está buscando el origen con este perfil del dispositivo; espere a que termine, o pulse la parada de emergencia, primero</translation>
    </message>
    <message>
        <source>The run does not start: %1 Nothing moved.</source>
        <translation>La ejecución no empieza: %1 No se movió nada.</translation>
    </message>
    <message>
        <source>a device fault</source>
        <translation>una falla del dispositivo</translation>
    </message>
    <message>
        <source>an emergency stop</source>
        <translation>una parada de emergencia</translation>
    </message>
    <message>
        <source>the platform was halted by %1 and nobody has acknowledged it yet. Check the patient, then press Acknowledge.</source>
        <translation>la plataforma se detuvo por %1 y nadie lo ha confirmado todavía. Revise al paciente y luego pulse Confirmar.</translation>
    </message>
    <message>
        <source>Homing does not start: %1</source>
        <translation>La búsqueda del origen no empieza: %1</translation>
    </message>
    <message>
        <source>the device halted (%1)%2</source>
        <translation>el dispositivo se detuvo (%1)%2</translation>
    </message>
    <message>
        <source>no actuator has moved for %1 s%2</source>
        <translation>ningún actuador se ha movido en %1 s%2</translation>
    </message>
    <message>
        <source>the device did not report itself homed within %1 s%2</source>
        <translation>el dispositivo no informó estar en el origen en %1 s%2</translation>
    </message>
    <message>
        <source>actuator %1 is %2 mm short of its home position</source>
        <translation>al actuador %1 le faltan %2 mm para llegar a su origen</translation>
    </message>
    <message numerus="yes">
        <source>The plan is not valid for this patient and device (%n invalid stretch(es)). Fix it in the composer; nothing moved.</source>
        <translation>
            <numerusform>El plan no es válido para este paciente y este dispositivo (%n tramo no válido). Corríjalo en el compositor; nada se movió.</numerusform>
            <numerusform>El plan no es válido para este paciente y este dispositivo (%n tramos no válidos). Corríjalo en el compositor; nada se movió.</numerusform>
        </translation>
    </message>
    <message>
        <source>The speed %1 % is not possible: it goes from %2 % to %3 % of the plan&apos;s.</source>
        <translation>La velocidad %1 % no es posible: va del %2 % al %3 % de la del plan.</translation>
    </message>
    <message>
        <source>No run is playing: the speed is set for the next one when it starts.</source>
        <translation>No hay ninguna ejecución en curso: la velocidad queda elegida para la próxima, al empezar.</translation>
    </message>
    <message>
        <source>The jog speed %1°/s is not possible: it is above 0 and at most %2°/s.</source>
        <translation>La velocidad de movimiento manual %1°/s no es posible: es mayor que 0 y como mucho %2°/s.</translation>
    </message>
    <message>
        <source>The jog could not be opened in the database, so it does not start: %1</source>
        <translation>El movimiento manual no se pudo abrir en la base de datos, así que no empieza: %1</translation>
    </message>
    <message>
        <source>Held: the platform&apos;s actuators or joints go no further this way.</source>
        <translation>Detenido: los actuadores o las articulaciones de la plataforma no van más allá en este sentido.</translation>
    </message>
    <message>
        <source>A range is marked during a jog, where the patient says stop.</source>
        <translation>El rango se marca durante un movimiento manual, donde el paciente dice basta.</translation>
    </message>
    <message>
        <source>No current measurement of the platform&apos;s pose: nothing was marked.</source>
        <translation>No hay una medida actual de la posición de la plataforma: no se marcó nada.</translation>
    </message>
    <message>
        <source>Nothing is marked: jog each direction and mark where the patient says stop.</source>
        <translation>No hay nada marcado: mueva a mano cada sentido y marque donde el paciente dice basta.</translation>
    </message>
    <message>
        <source>Mark both directions of an axis, or neither to keep its last assessment. Not marked: %1.</source>
        <translation>Marque los dos sentidos de un eje, o ninguno para conservar su última valoración. Sin marcar: %1.</translation>
    </message>
    <message>
        <source>The marks of one axis are the wrong way round (each direction&apos;s mark must lie on its own side): mark them again.</source>
        <translation>Las marcas de un eje están al revés (la marca de cada sentido debe quedar de su lado): márquelas de nuevo.</translation>
    </message>
    <message>
        <source>The assessment was not recorded: %1</source>
        <translation>La valoración no se registró: %1</translation>
    </message>
    <message>
        <source>the device did not confirm that it stopped: use the platform&apos;s hardware emergency stop, check the patient, then press Acknowledge.</source>
        <translation>el dispositivo no confirmó que se detuvo: use la parada de emergencia física de la plataforma, revise al paciente y después pulse Confirmar.</translation>
    </message>
    <message>
        <source>%1; then the device did not confirm that it stopped: use the platform&apos;s hardware emergency stop</source>
        <translation>%1; después el dispositivo no confirmó que se detuvo: use la parada de emergencia física de la plataforma</translation>
    </message>
    <message>
        <source>The marks were made with %1 on the platform, not %2: jog again with this patient.</source>
        <translation>Las marcas se hicieron con %1 en la plataforma, no con %2: vuelva a mover el pie con este paciente.</translation>
    </message>
</context>
<context>
    <name>talus::console</name>
    <message>
        <source>The saved device profile %1 cannot be used (%2). Plans are checked against the built-in default device; Home and Start stay off until you choose a device profile in Settings.</source>
        <translation>El perfil de dispositivo guardado %1 no se puede usar (%2). Los planes se comprueban con el dispositivo predeterminado integrado; Origen e Iniciar quedan desactivados hasta que elija un perfil de dispositivo en Configuración.</translation>
    </message>
    <message>
        <source>The saved device profile could not be loaded: choose a device profile in Settings before the device moves.</source>
        <translation>No se pudo cargar el perfil de dispositivo guardado: elija un perfil de dispositivo en Configuración antes de que el dispositivo se mueva.</translation>
    </message>
</context>
<context>
    <name>talus::ui</name>
    <message>
        <source>Abduction / adduction</source>
        <translation>Abducción / aducción</translation>
    </message>
    <message>
        <source>Dorsiflexion / plantarflexion</source>
        <translation>Dorsiflexión / flexión plantar</translation>
    </message>
    <message>
        <source>Eversion / inversion</source>
        <translation>Eversión / inversión</translation>
    </message>
    <message>
        <source>Circumduction</source>
        <translation>Circunducción</translation>
    </message>
    <message>
        <source>Poses placed by hand</source>
        <translation>Posturas colocadas a mano</translation>
    </message>
    <message>
        <source>neutral</source>
        <translation>neutra</translation>
    </message>
    <message>
        <source>abduction</source>
        <translation>abducción</translation>
    </message>
    <message>
        <source>adduction</source>
        <translation>aducción</translation>
    </message>
    <message>
        <source>dorsiflexion</source>
        <translation>dorsiflexión</translation>
    </message>
    <message>
        <source>plantarflexion</source>
        <translation>flexión plantar</translation>
    </message>
    <message>
        <source>eversion</source>
        <translation>eversión</translation>
    </message>
    <message>
        <source>inversion</source>
        <translation>inversión</translation>
    </message>
    <message>
        <source>Minimum jerk (smoothest)</source>
        <translation>Suave (mínimo tirón)</translation>
    </message>
    <message>
        <source>Cosine</source>
        <translation>Coseno</translation>
    </message>
    <message>
        <source>Trapezoid (constant acceleration)</source>
        <translation>Trapecio (aceleración constante)</translation>
    </message>
    <message>
        <source>%1 × at %2/s</source>
        <translation>%1 × a %2/s</translation>
    </message>
    <message>
        <source>%1: dorsiflexion %2 to %3, eversion %4 to %5, %6</source>
        <translation>%1: dorsiflexión %2 a %3, eversión %4 a %5, %6</translation>
    </message>
    <message>
        <source>%1: %2 poses, %3 ×</source>
        <translation>%1: %2 posturas, %3 ×</translation>
    </message>
    <message>
        <source>Pose not a number</source>
        <translation>Postura no numérica</translation>
    </message>
    <message>
        <source>Leg too short (stroke minimum)</source>
        <translation>Actuador demasiado corto (carrera mínima)</translation>
    </message>
    <message>
        <source>Leg too long (stroke maximum)</source>
        <translation>Actuador demasiado largo (carrera máxima)</translation>
    </message>
    <message>
        <source>Base joint bent too far</source>
        <translation>Articulación de la base demasiado doblada</translation>
    </message>
    <message>
        <source>Platform joint bent too far</source>
        <translation>Articulación de la plataforma demasiado doblada</translation>
    </message>
    <message>
        <source>Actuator too fast</source>
        <translation>Actuador demasiado rápido</translation>
    </message>
    <message>
        <source>Too close to a singular pose</source>
        <translation>Demasiado cerca de una postura singular</translation>
    </message>
    <message>
        <source>Outside the device&apos;s clinical range</source>
        <translation>Fuera del rango clínico del dispositivo</translation>
    </message>
    <message>
        <source>Outside the patient&apos;s pain-free range</source>
        <translation>Fuera del rango sin dolor del paciente</translation>
    </message>
    <message>
        <source>exercise %1</source>
        <translation>ejercicio %1</translation>
    </message>
    <message>
        <source>, repetition %1</source>
        <translation>, repetición %1</translation>
    </message>
    <message>
        <source>, %1 to %2</source>
        <translation>, %1 a %2</translation>
    </message>
    <message>
        <source>Beyond the limit by %1.</source>
        <translation>Supera el límite en %1.</translation>
    </message>
    <message>
        <source>Suggested fix:</source>
        <translation>Corrección sugerida:</translation>
    </message>
    <message>
        <source>No single setting fixes this one: change the exercise by hand.</source>
        <translation>Ningún ajuste por sí solo lo corrige: modifique el ejercicio a mano.</translation>
    </message>
    <message>
        <source>Session report</source>
        <translation>Informe de la sesión</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <source>Sport</source>
        <translation>Deporte</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Ejecución</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Dispositivo</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <source>Ended</source>
        <translation>Fin</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>no registrado</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Duración</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Muestras</translation>
    </message>
    <message>
        <source>Exercises</source>
        <translation>Ejercicios</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>Eventos</translation>
    </message>
    <message>
        <source>None: the run went as planned.</source>
        <translation>Ninguno: la ejecución fue según lo planeado.</translation>
    </message>
    <message>
        <source>Leg lengths, commanded (solid) and measured (dotted)</source>
        <translation>Longitudes de los actuadores, ordenadas (continua) y medidas (punteada)</translation>
    </message>
    <message>
        <source>The report could not be written to %1.</source>
        <translation>No se pudo escribir el informe en %1.</translation>
    </message>
    <message>
        <source>The report could not be moved to %1 (it is in %2).</source>
        <translation>No se pudo mover el informe a %1 (está en %2).</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>interrumpida</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>completada</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>detenida</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>parada de emergencia</translation>
    </message>
    <message>
        <source>device fault</source>
        <translation>falla del dispositivo</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>en pausa</translation>
    </message>
    <message>
        <source>resumed</source>
        <translation>reanudada</translation>
    </message>
    <message>
        <source>fault</source>
        <translation>falla</translation>
    </message>
    <message>
        <source>note</source>
        <translation>nota</translation>
    </message>
    <message>
        <source>A pose of the plan is not a number (NaN or infinite).</source>
        <translation>Una pose del plan no es un número (NaN o infinito).</translation>
    </message>
    <message>
        <source>Leg %1 would be %2 mm long; its stroke starts at %3 mm.</source>
        <translation>El actuador %1 mediría %2 mm; su carrera empieza en %3 mm.</translation>
    </message>
    <message>
        <source>Leg %1 would be %2 mm long; its stroke ends at %3 mm.</source>
        <translation>El actuador %1 mediría %2 mm; su carrera termina en %3 mm.</translation>
    </message>
    <message>
        <source>The base joint of leg %1 would bend %2°; it allows %3°.</source>
        <translation>La articulación de la base del actuador %1 se doblaría %2°; admite %3°.</translation>
    </message>
    <message>
        <source>The platform joint of leg %1 would bend %2°; it allows %3°.</source>
        <translation>La articulación de la plataforma del actuador %1 se doblaría %2°; admite %3°.</translation>
    </message>
    <message>
        <source>Leg %1 would move at %2 mm/s; the actuators allow %3 mm/s.</source>
        <translation>El actuador %1 se movería a %2 mm/s; los actuadores admiten %3 mm/s.</translation>
    </message>
    <message>
        <source>The plan reaches %1; the device&apos;s clinical range stops at %2.</source>
        <translation>El plan llega a %1; el rango clínico del dispositivo termina en %2.</translation>
    </message>
    <message>
        <source>The plan reaches %1; the patient&apos;s pain-free range stops at %2.</source>
        <translation>El plan llega a %1; el rango sin dolor del paciente termina en %2.</translation>
    </message>
    <message>
        <source>Set the glide speed between exercises from %1°/s to %2°/s.</source>
        <translation>Cambie la velocidad de transición entre ejercicios de %1°/s a %2°/s.</translation>
    </message>
    <message>
        <source>Set %1 from %2 to %3.</source>
        <translation>Cambie %1 de %2 a %3.</translation>
    </message>
    <message>
        <source>“To” of exercise %1</source>
        <translation>«Hasta» del ejercicio %1</translation>
    </message>
    <message>
        <source>“From” of exercise %1</source>
        <translation>«Desde» del ejercicio %1</translation>
    </message>
    <message>
        <source>the peak speed of exercise %1</source>
        <translation>la velocidad máxima del ejercicio %1</translation>
    </message>
    <message>
        <source>the time of pose %1 of exercise %2</source>
        <translation>el tiempo de la pose %1 del ejercicio %2</translation>
    </message>
    <message>
        <source>%1 of pose %2 of exercise %3</source>
        <translation>%1 de la pose %2 del ejercicio %3</translation>
    </message>
    <message>
        <source>The session is complete.</source>
        <translation>La sesión está completa.</translation>
    </message>
    <message>
        <source>Stopped at %1 of the plan; the platform went back to neutral.</source>
        <translation>Detenida en %1 del plan; la plataforma volvió a la posición neutra.</translation>
    </message>
    <message>
        <source>Emergency stop at %1 of the plan: the platform halted where it was.</source>
        <translation>Parada de emergencia en %1 del plan: la plataforma se detuvo donde estaba.</translation>
    </message>
    <message>
        <source>Device fault at %1 of the plan: %2. The platform was halted.</source>
        <translation>Falla del dispositivo en %1 del plan: %2. La plataforma se detuvo.</translation>
    </message>
    <message>
        <source>Kept: run %1 with %2 samples and every event, saved as &quot;%3&quot;; it can be replayed.</source>
        <translation>Conservado: ejecución %1 con %2 muestras y todos los eventos, guardada como «%3»; se puede repetir.</translation>
    </message>
    <message>
        <source>The log of run %1 is incomplete: %2. What was written before is kept.</source>
        <translation>El registro de la ejecución %1 está incompleto: %2. Se conserva lo escrito antes.</translation>
    </message>
    <message>
        <source>in progress</source>
        <translation>en curso</translation>
    </message>
    <message>
        <source>angle</source>
        <translation>ángulo</translation>
    </message>
    <message>
        <source>Shrink both ranges of exercise %1 towards neutral to %2 % of their size.</source>
        <translation>Reduzca los dos rangos del ejercicio %1 hacia la posición neutra, al %2 % de su tamaño.</translation>
    </message>
    <message>
        <source>the lower end of the dorsiflexion range of exercise %1</source>
        <translation>el extremo inferior del rango de dorsiflexión del ejercicio %1</translation>
    </message>
    <message>
        <source>the upper end of the dorsiflexion range of exercise %1</source>
        <translation>el extremo superior del rango de dorsiflexión del ejercicio %1</translation>
    </message>
    <message>
        <source>the lower end of the eversion range of exercise %1</source>
        <translation>el extremo inferior del rango de eversión del ejercicio %1</translation>
    </message>
    <message>
        <source>the upper end of the eversion range of exercise %1</source>
        <translation>el extremo superior del rango de eversión del ejercicio %1</translation>
    </message>
    <message>
        <source>Slow the poses of exercise %1 down: stretch their times by %2 % (the last one from %3 s to %4 s).</source>
        <translation>Haga más lentas las posturas del ejercicio %1: alargue sus tiempos un %2 % (la última de %3 s a %4 s).</translation>
    </message>
    <message>
        <source>Move pose %1 of exercise %2 towards neutral, to %3 % of its angles.</source>
        <translation>Acerque la postura %1 del ejercicio %2 a la posición neutra, al %3 % de sus ángulos.</translation>
    </message>
    <message>
        <source>Actuator overloaded</source>
        <translation>Actuador sobrecargado</translation>
    </message>
    <message>
        <source>Actuator %1 would have to push or pull %2 N to move and hold the foot here; it is rated for %3 N.</source>
        <translation>El actuador %1 tendría que empujar o tirar con %2 N para mover y sostener el pie aquí; admite %3 N.</translation>
    </message>
    <message>
        <source>The platform would come too close to a position where the actuators lose control of its movement, and could not hold the foot steadily there.</source>
        <translation>La plataforma se acercaría demasiado a una posición en la que los actuadores pierden el control de su movimiento, y no podría sostener el pie con firmeza.</translation>
    </message>
    <message>
        <source>Condition number of the orientation Jacobian: %1 (the bound is %2).</source>
        <translation>Número de condición del jacobiano de orientación: %1 (el límite es %2).</translation>
    </message>
    <message>
        <source>Worst value %1 %3, bound %2 %3.</source>
        <translation>Peor valor %1 %3, límite %2 %3.</translation>
    </message>
    <message>
        <source>pain</source>
        <translation>dolor</translation>
    </message>
    <message>
        <source>speed</source>
        <translation>velocidad</translation>
    </message>
    <message>
        <source>device</source>
        <translation>dispositivo</translation>
    </message>
    <message>
        <source>Run by</source>
        <translation>Realizada por</translation>
    </message>
    <message>
        <source>not recorded (no accounts)</source>
        <translation>no registrado (sin cuentas)</translation>
    </message>
    <message>
        <source>Device details</source>
        <translation>Detalles del dispositivo</translation>
    </message>
    <message>
        <source>What the device layer noted during the run, for the engineer who looks after the platform.</source>
        <translation>Lo que anotó la capa del dispositivo durante la ejecución, para el ingeniero que mantiene la plataforma.</translation>
    </message>
    <message>
        <source>The jog ended; the platform holds where it was left.</source>
        <translation>El movimiento manual terminó; la plataforma se mantiene donde quedó.</translation>
    </message>
    <message>
        <source>The jog did not start: %1.</source>
        <translation>El movimiento manual no empezó: %1.</translation>
    </message>
    <message>
        <source>Emergency stop during the jog: the platform halted where it was.</source>
        <translation>Parada de emergencia durante el movimiento manual: la plataforma se detuvo donde estaba.</translation>
    </message>
    <message>
        <source>Device fault during the jog: %1. The platform was halted.</source>
        <translation>Fallo del dispositivo durante el movimiento manual: %1. La plataforma se detuvo.</translation>
    </message>
    <message>
        <source>Ankle pulled off its axis</source>
        <translation>Tobillo desplazado de su eje</translation>
    </message>
    <message>
        <source>The foot would be carried %1 cm away from where the ankle&apos;s axis is at rest; the strap and the shank can take %2 cm.</source>
        <translation>El pie se desplazaría %1 cm del lugar donde está el eje del tobillo en reposo; la correa y la pierna admiten %2 cm.</translation>
    </message>
    <message>
        <source>%1/10</source>
        <translation>%1/10</translation>
    </message>
    <message>
        <source>%1 (measured)</source>
        <translation>%1 (medida)</translation>
    </message>
    <message>
        <source>%1 (commanded)</source>
        <translation>%1 (ordenada)</translation>
    </message>
    <message>
        <source>Pain button at %1, at %2; no rating recorded.</source>
        <translation>Botón de dolor a los %1, en %2; sin valoración registrada.</translation>
    </message>
    <message>
        <source>Pain button at %1, at %2; rated %3/10, which reached the stop rule (%4/10).</source>
        <translation>Botón de dolor a los %1, en %2; valorado %3/10, lo que alcanzó la regla de parada (%4/10).</translation>
    </message>
    <message>
        <source>Pain button at %1, at %2; rated %3/10.</source>
        <translation>Botón de dolor a los %1, en %2; valorado %3/10.</translation>
    </message>
    <message>
        <source>Pain before the run: %1; after it: %2.</source>
        <translation>Dolor antes de la ejecución: %1; después: %2.</translation>
    </message>
    <message>
        <source>The Pain button was not pressed.</source>
        <translation>No se pulsó el botón de dolor.</translation>
    </message>
    <message>
        <source>The patient&apos;s stop rule: stop the session at %1/10.</source>
        <translation>Regla de parada del paciente: detener la sesión a %1/10.</translation>
    </message>
    <message>
        <source>No range-of-motion assessment was recorded before this run: its plan was checked against the device&apos;s clinical range only.</source>
        <translation>No se registró ninguna valoración del rango de movimiento antes de esta ejecución: su plan se comprobó solo con el rango clínico del dispositivo.</translation>
    </message>
    <message>
        <source>measured on the device</source>
        <translation>medida en el dispositivo</translation>
    </message>
    <message>
        <source>entered by hand</source>
        <translation>introducida a mano</translation>
    </message>
    <message>
        <source>Pain-free limits from the assessment of %1 (%2), the one in force when the run started.</source>
        <translation>Límites sin dolor de la valoración del %1 (%2), la vigente cuando empezó la ejecución.</translation>
    </message>
    <message>
        <source>Planned and reached</source>
        <translation>Planificado y alcanzado</translation>
    </message>
    <message>
        <source>Pain</source>
        <translation>Dolor</translation>
    </message>
    <message>
        <source>The patient&apos;s records could not be read: the planned and reached ranges and the pain are left out of this report.</source>
        <translation>No se pudieron leer los registros del paciente: los rangos planificados y alcanzados y el dolor no figuran en este informe.</translation>
    </message>
    <message>
        <source>left foot</source>
        <translation>pie izquierdo</translation>
    </message>
    <message>
        <source>right foot</source>
        <translation>pie derecho</translation>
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
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Stopped before anything moved: the run&apos;s log could not be written (%1).</source>
        <translation>Detenida antes de que nada se moviera: no se pudo escribir el registro de la ejecución (%1).</translation>
    </message>
    <message>
        <source>Stopping: the run&apos;s log could not be written (%1).</source>
        <translation>Deteniendo: no se pudo escribir el registro de la ejecución (%1).</translation>
    </message>
    <message>
        <source>Stopped by the clinician before anything moved.</source>
        <translation>Detenida por el profesional antes de que nada se moviera.</translation>
    </message>
    <message>
        <source>Stopped by the clinician; the platform returns to neutral.</source>
        <translation>Detenida por el profesional; la plataforma vuelve a la posición neutra.</translation>
    </message>
    <message>
        <source>not rated</source>
        <translation>sin valorar</translation>
    </message>
    <message>
        <source>Pre-session checklist: foot on the platform confirmed: %1 (%2); foot strapped: %3; pain-free limits confirmed today: %4; pain before: %5.</source>
        <translation>Lista previa a la sesión: pie sobre la plataforma confirmado: %1 (%2); pie sujeto con las correas: %3; límites sin dolor confirmados hoy: %4; dolor antes: %5.</translation>
    </message>
    <message>
        <source>Pain button pressed at %1 (commanded; no current measurement). The platform slows to a hold.</source>
        <translation>Botón de dolor pulsado en %1 (ordenada; sin medida actual). La plataforma frena hasta detenerse.</translation>
    </message>
    <message>
        <source>Pain button pressed at %1 (commanded), measured %2. The platform slows to a hold.</source>
        <translation>Botón de dolor pulsado en %1 (ordenada), medida %2. La plataforma frena hasta detenerse.</translation>
    </message>
    <message>
        <source>The jog ended at %1.</source>
        <translation>El movimiento manual terminó en %1.</translation>
    </message>
    <message>
        <source>Range marked: %1 stops at %2° (measured).</source>
        <translation>Rango marcado: la %1 llega hasta %2° (medida).</translation>
    </message>
    <message>
        <source>The run started at %1 of the plan&apos;s speed.</source>
        <translation>La ejecución empezó al %1 de la velocidad del plan.</translation>
    </message>
    <message>
        <source>Speed set to %1 of the plan&apos;s (was %2) at %3 of the plan.</source>
        <translation>Velocidad fijada al %1 de la del plan (era %2) a los %3 del plan.</translation>
    </message>
    <message>
        <source>Paused at %1 of the plan.</source>
        <translation>En pausa a los %1 del plan.</translation>
    </message>
    <message>
        <source>Resumed at %1 of the plan.</source>
        <translation>Reanudada a los %1 del plan.</translation>
    </message>
    <message>
        <source>Back at neutral after the stop.</source>
        <translation>De vuelta en la posición neutra tras la detención.</translation>
    </message>
    <message>
        <source>Emergency stop pressed: the platform halted where it was.</source>
        <translation>Parada de emergencia pulsada: la plataforma se detuvo donde estaba.</translation>
    </message>
    <message>
        <source>Device fault: the platform was halted (the device layer says: %1).</source>
        <translation>Falla del dispositivo: la plataforma se detuvo (la capa del dispositivo indica: %1).</translation>
    </message>
    <message>
        <source>The jog ended before it moved.</source>
        <translation>El movimiento manual terminó antes de moverse.</translation>
    </message>
    <message>
        <source>Foot on the platform: %1 (the plan is mirrored onto the platform for it).</source>
        <translation>Pie sobre la plataforma: %1 (el plan se refleja en la plataforma para ese pie).</translation>
    </message>
    <message>
        <source>The foot on the platform (%1) is not the patient&apos;s recorded injured side (%2); confirmed by the clinician.</source>
        <translation>El pie sobre la plataforma (%1) no es el lado lesionado registrado del paciente (%2); confirmado por el profesional.</translation>
    </message>
    <message>
        <source>The pain before the run could not be stored on its own: %1</source>
        <translation>El dolor antes de la ejecución no se pudo guardar aparte: %1</translation>
    </message>
    <message>
        <source>Pain rated %1/10.</source>
        <translation>Dolor valorado en %1/10.</translation>
    </message>
    <message>
        <source>Pain %1/10 reaches the patient&apos;s stop rule (%2/10): the session is stopped.</source>
        <translation>El dolor de %1/10 alcanza la regla de parada del paciente (%2/10): la sesión se detiene.</translation>
    </message>
    <message>
        <source>Device profile changed from %1 to %2, confirmed although it allows more (%3 limits looser; the Settings screen listed them).</source>
        <translation>Perfil del dispositivo cambiado de %1 a %2, confirmado aunque permite más (%3 límites más amplios; la pantalla Configuración los enumeró).</translation>
    </message>
    <message>
        <source>Jog at %1°/s; %2 on the platform.</source>
        <translation>Movimiento manual a %1°/s; %2 sobre la plataforma.</translation>
    </message>
    <message>
        <source>Not started: the run&apos;s log could not be opened (%1).</source>
        <translation>No iniciada: no se pudo abrir el registro de la ejecución (%1).</translation>
    </message>
    <message>
        <source>the device heard nothing from the console in time</source>
        <translation>el dispositivo no recibió nada de la consola a tiempo</translation>
    </message>
    <message>
        <source>a command beyond an actuator&apos;s stroke</source>
        <translation>una orden más allá de la carrera de un actuador</translation>
    </message>
    <message>
        <source>a command faster than the actuators may move</source>
        <translation>una orden más rápida de lo que pueden moverse los actuadores</translation>
    </message>
    <message>
        <source>an actuator stalled</source>
        <translation>un actuador bloqueado</translation>
    </message>
    <message>
        <source>too many garbled messages from the console</source>
        <translation>demasiados mensajes dañados de la consola</translation>
    </message>
    <message>
        <source>the hardware stop button</source>
        <translation>el botón de parada física</translation>
    </message>
    <message>
        <source>its queue of timed commands ran dry</source>
        <translation>su cola de órdenes temporizadas se vació</translation>
    </message>
    <message>
        <source>a timed command its queue could not take</source>
        <translation>una orden temporizada que su cola no pudo aceptar</translation>
    </message>
    <message>
        <source>an internal fault of its controller</source>
        <translation>una falla interna de su controlador</translation>
    </message>
    <message>
        <source>the device reported %1</source>
        <translation>el dispositivo informó de %1</translation>
    </message>
    <message>
        <source>the device halted itself without saying why</source>
        <translation>el dispositivo se detuvo solo sin decir por qué</translation>
    </message>
    <message>
        <source>the device&apos;s answer could not be believed (its lengths, clock or state)</source>
        <translation>no se pudo dar por buena la respuesta del dispositivo (sus longitudes, su reloj o su estado)</translation>
    </message>
    <message>
        <source>the console&apos;s safety limiter refused a command, which never reached the device, and halted it</source>
        <translation>el limitador de seguridad de la consola rechazó una orden, que nunca llegó al dispositivo, y lo detuvo</translation>
    </message>
    <message>
        <source>the connection to the device failed</source>
        <translation>falló la conexión con el dispositivo</translation>
    </message>
    <message>
        <source>the device did not answer for %1 ms (the bound is %2 ms)</source>
        <translation>el dispositivo no respondió durante %1 ms (el límite es %2 ms)</translation>
    </message>
    <message>
        <source>the device stopped answering</source>
        <translation>el dispositivo dejó de responder</translation>
    </message>
    <message>
        <source>actuator %1 did not follow its command: %2 mm off (the bound is %3 mm), a stalled actuator or a drifting sensor</source>
        <translation>el actuador %1 no siguió su orden: %2 mm de desvío (el límite es %3 mm), un actuador bloqueado o un sensor que deriva</translation>
    </message>
    <message>
        <source>the console fell behind the device&apos;s queue of timed commands</source>
        <translation>la consola se retrasó respecto de la cola de órdenes temporizadas del dispositivo</translation>
    </message>
    <message>
        <source>homing did not finish within %1 s</source>
        <translation>la búsqueda del origen no terminó en %1 s</translation>
    </message>
    <message>
        <source>the platform&apos;s pose could not be told from its measured lengths</source>
        <translation>no se pudo deducir la postura de la plataforma a partir de sus longitudes medidas</translation>
    </message>
    <message>
        <source>the device&apos;s clock was not known yet, so nothing could be queued</source>
        <translation>aún no se conocía el reloj del dispositivo, así que no se pudo encolar nada</translation>
    </message>
    <message>
        <source>the device cannot play this run as it is set up</source>
        <translation>el dispositivo no puede reproducir esta ejecución tal como está configurada</translation>
    </message>
    <message>
        <source>the console&apos;s own program failed</source>
        <translation>falló el propio programa de la consola</translation>
    </message>
    <message>
        <source>Device fault: %1. The platform was halted.</source>
        <translation>Falla del dispositivo: %1. La plataforma se detuvo.</translation>
    </message>
    <message>
        <source>Audit trail</source>
        <translation>Registro de auditoría</translation>
    </message>
    <message>
        <source>ended at entry %1 (hash %2) when this report was made; an administrator checks that no entry after it was removed with “talus-cli audit verify --anchor %1:%2”</source>
        <translation>terminaba en la entrada %1 (hash %2) cuando se hizo este informe; un administrador comprueba que no se eliminó ninguna entrada posterior con «talus-cli audit verify --anchor %1:%2»</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>en movimiento</translation>
    </message>
    <message>
        <source>holding a position, ready to move</source>
        <translation>manteniendo una posición, listo para moverse</translation>
    </message>
    <message>
        <source>idle, not homed</source>
        <translation>en reposo, sin posición de origen</translation>
    </message>
    <message>
        <source>homing</source>
        <translation>yendo a la posición de origen</translation>
    </message>
    <message>
        <source>THE DEVICE DID NOT CONFIRM THAT IT STOPPED: it answered the stop saying it is %1</source>
        <translation>EL DISPOSITIVO NO CONFIRMÓ QUE SE DETUVO: respondió a la parada diciendo que está %1</translation>
    </message>
    <message>
        <source>THE DEVICE DID NOT CONFIRM THAT IT STOPPED: the stop could not be sent to it</source>
        <translation>EL DISPOSITIVO NO CONFIRMÓ QUE SE DETUVO: no se le pudo enviar la parada</translation>
    </message>
    <message>
        <source>THE DEVICE DID NOT CONFIRM THAT IT STOPPED: the connection failed before it answered</source>
        <translation>EL DISPOSITIVO NO CONFIRMÓ QUE SE DETUVO: la conexión falló antes de que respondiera</translation>
    </message>
    <message>
        <source>THE DEVICE DID NOT CONFIRM THAT IT STOPPED: no answer to the stop within %1 ms</source>
        <translation>EL DISPOSITIVO NO CONFIRMÓ QUE SE DETUVO: ninguna respuesta a la parada en %1 ms</translation>
    </message>
    <message>
        <source>actuator %1 made %2 % of the %3 mm it was commanded to move: the platform did not follow the motion</source>
        <translation>el actuador %1 hizo el %2 % de los %3 mm que se le ordenó mover: la plataforma no siguió el movimiento</translation>
    </message>
    <message>
        <source>the device did not say it holds at the end of the motion within %1 ms</source>
        <translation>el dispositivo no indicó que se mantiene al final del movimiento en %1 ms</translation>
    </message>
    <message>
        <source>%1. Use the platform&apos;s hardware emergency stop.</source>
        <translation>%1. Use la parada de emergencia física de la plataforma.</translation>
    </message>
    <message>
        <source>%1 (at %2 of the plan). Press the platform&apos;s hardware emergency stop now, or switch the platform off.</source>
        <translation>%1 (en %2 del plan). Pulse ahora la parada de emergencia física de la plataforma, o apague la plataforma.</translation>
    </message>
    <message>
        <source>%1 (during the jog). Press the platform&apos;s hardware emergency stop now, or switch the platform off.</source>
        <translation>%1 (durante el movimiento manual). Pulse ahora la parada de emergencia física de la plataforma, o apague la plataforma.</translation>
    </message>
    <message>
        <source>Emergency stop by the program: the console closed while the run played and halted the platform itself; nobody pressed the stop.</source>
        <translation>Parada de emergencia del programa: la consola se cerró mientras se ejecutaba la sesión y detuvo la plataforma por sí misma; nadie pulsó la parada.</translation>
    </message>
</context>
<context>
    <name>talus::ui::AccountsPanel</name>
    <message>
        <source>%1 is this database&apos;s admin and is logged in.</source>
        <translation>%1 es el administrador de esta base de datos y ha iniciado sesión.</translation>
    </message>
    <message>
        <source>User accounts</source>
        <translation>Cuentas de usuario</translation>
    </message>
    <message>
        <source>No database is open: its accounts are shown once one is.</source>
        <translation>No hay ninguna base de datos abierta: sus cuentas se muestran cuando se abra una.</translation>
    </message>
    <message>
        <source>Add a user</source>
        <translation>Añadir un usuario</translation>
    </message>
    <message>
        <source>&amp;Name</source>
        <translation>&amp;Nombre</translation>
    </message>
    <message>
        <source>&amp;Role</source>
        <translation>&amp;Rol</translation>
    </message>
    <message>
        <source>Pass&amp;word</source>
        <translation>&amp;Contraseña</translation>
    </message>
    <message>
        <source>Confir&amp;m password</source>
        <translation>Confir&amp;mar contraseña</translation>
    </message>
    <message>
        <source>Add &amp;user</source>
        <translation>Añadir &amp;usuario</translation>
    </message>
    <message>
        <source>New pa&amp;ssword</source>
        <translation>Nueva c&amp;ontraseña</translation>
    </message>
    <message>
        <source>R&amp;epeat new password</source>
        <translation>Repetir nue&amp;va contraseña</translation>
    </message>
    <message>
        <source>Se&amp;t password</source>
        <translation>Cambiar contra&amp;seña</translation>
    </message>
    <message>
        <source>The accounts cannot be read: %1</source>
        <translation>No se pueden leer las cuentas: %1</translation>
    </message>
    <message>
        <source>Choose a user to set a password</source>
        <translation>Elija un usuario para cambiar su contraseña</translation>
    </message>
    <message>
        <source>Password of %1</source>
        <translation>Contraseña de %1</translation>
    </message>
    <message>
        <source>The two passwords differ; nobody was added.</source>
        <translation>Las dos contraseñas no coinciden; no se añadió a nadie.</translation>
    </message>
    <message>
        <source>%1 was added (%2).</source>
        <translation>Se añadió a %1 (%2).</translation>
    </message>
    <message>
        <source>Nobody was added: %1</source>
        <translation>No se añadió a nadie: %1</translation>
    </message>
    <message>
        <source>The two passwords differ; the password was not changed.</source>
        <translation>Las dos contraseñas no coinciden; la contraseña no se cambió.</translation>
    </message>
    <message>
        <source>The password of %1 was changed.</source>
        <translation>Se cambió la contraseña de %1.</translation>
    </message>
    <message>
        <source>The password was not changed: %1</source>
        <translation>La contraseña no se cambió: %1</translation>
    </message>
    <message>
        <source>Only an admin adds users, sets another user&apos;s password, or changes a user&apos;s role or account.</source>
        <translation>Solo un administrador añade usuarios, cambia la contraseña de otro usuario o cambia el rol o la cuenta de un usuario.</translation>
    </message>
    <message>
        <source>Choose a user to change their account</source>
        <translation>Elija un usuario para cambiar su cuenta</translation>
    </message>
    <message>
        <source>Account of %1</source>
        <translation>Cuenta de %1</translation>
    </message>
    <message>
        <source>%1 may log in again.</source>
        <translation>%1 puede volver a iniciar sesión.</translation>
    </message>
    <message>
        <source>%1 may no longer log in; what they recorded keeps their name.</source>
        <translation>%1 ya no puede iniciar sesión; lo que registró conserva su nombre.</translation>
    </message>
    <message>
        <source>The account was not changed: %1</source>
        <translation>La cuenta no se cambió: %1</translation>
    </message>
    <message>
        <source>%1 is now %2.</source>
        <translation>%1 es ahora %2.</translation>
    </message>
    <message>
        <source>The role was not changed: %1</source>
        <translation>El rol no se cambió: %1</translation>
    </message>
    <message>
        <source>Disa&amp;ble account</source>
        <translation>&amp;Quitar el acceso</translation>
    </message>
    <message>
        <source>Ena&amp;ble account</source>
        <translation>&amp;Devolver el acceso</translation>
    </message>
    <message>
        <source>Remove admin rig&amp;hts</source>
        <translation>&amp;Hacer terapeuta</translation>
    </message>
    <message>
        <source>Give admin rig&amp;hts</source>
        <translation>&amp;Hacer administrador</translation>
    </message>
    <message>
        <source>Your own account: another admin changes it</source>
        <translation>Su propia cuenta: la cambia otro administrador</translation>
    </message>
</context>
<context>
    <name>talus::ui::AcknowledgePanel</name>
    <message>
        <source>Check the patient, then acknowledge</source>
        <translation>Revise al paciente y luego confirme</translation>
    </message>
    <message>
        <source>&amp;Acknowledge:
the patient is checked</source>
        <translation>&amp;Confirmar:
paciente revisado</translation>
    </message>
    <message>
        <source>Alt+A, or Tab to it and Enter. Home and Start stay off until then.</source>
        <translation>Alt+C, o Tab hasta aquí e Intro. Origen e Iniciar siguen desactivados hasta entonces.</translation>
    </message>
    <message>
        <source>A device fault halted the platform while it was homing: %1.</source>
        <translation>Una falla del dispositivo detuvo la plataforma mientras buscaba el origen: %1.</translation>
    </message>
    <message>
        <source>The emergency stop halted the platform while it was homing.</source>
        <translation>La parada de emergencia detuvo la plataforma mientras buscaba el origen.</translation>
    </message>
    <message>
        <source>A device fault halted the platform at %1 of the plan: %2.</source>
        <translation>Una falla del dispositivo detuvo la plataforma en el minuto %1 del plan: %2.</translation>
    </message>
    <message>
        <source>The emergency stop halted the platform at %1 of the plan.</source>
        <translation>La parada de emergencia detuvo la plataforma en el minuto %1 del plan.</translation>
    </message>
    <message>
        <source>Ask the patient about pain and look at the ankle and the foot: the platform stopped where it was, and may hold the ankle there.</source>
        <translation>Pregunte al paciente si siente dolor y observe el tobillo y el pie: la plataforma se detuvo donde estaba y puede mantener el tobillo en esa posición.</translation>
    </message>
    <message>
        <source>If the ankle is held in an uncomfortable position, loosen the straps and lift the foot off the plate before anything moves again.</source>
        <translation>Si el tobillo queda en una posición incómoda, afloje las correas y retire el pie de la plataforma antes de que algo vuelva a moverse.</translation>
    </message>
    <message>
        <source>Check that nothing touches or blocks the platform and its three actuators.</source>
        <translation>Compruebe que nada toque ni bloquee la plataforma ni sus tres actuadores.</translation>
    </message>
    <message>
        <source>The device reported a fault: it will be homed again before the next run. If the same fault comes back, do not use the platform and call its technician.</source>
        <translation>El dispositivo informó una falla: volverá a buscar el origen antes de la próxima ejecución. Si la misma falla se repite, no use la plataforma y llame a su técnico.</translation>
    </message>
    <message>
        <source>Then press Acknowledge. Home and Start stay off until you do.</source>
        <translation>Luego pulse Confirmar. Origen e Iniciar siguen desactivados hasta que lo haga.</translation>
    </message>
    <message>
        <source>THE DEVICE DID NOT CONFIRM THAT IT STOPPED. Press the platform&apos;s hardware emergency stop now, or switch the platform off.</source>
        <translation>EL DISPOSITIVO NO CONFIRMÓ QUE SE DETUVO. Pulse ahora la parada de emergencia física de la plataforma, o apague la plataforma.</translation>
    </message>
    <message>
        <source>First press the platform&apos;s hardware emergency stop, or switch the platform off: the console sent its stop, but the device did not say that it stopped, and it may still move.</source>
        <translation>Primero pulse la parada de emergencia física de la plataforma, o apáguela: la consola envió su parada, pero el dispositivo no indicó que se detuvo y puede seguir moviéndose.</translation>
    </message>
</context>
<context>
    <name>talus::ui::BoundedTraceChart</name>
    <message>
        <source>time (s)</source>
        <translation>tiempo (s)</translation>
    </message>
</context>
<context>
    <name>talus::ui::CaitForm</name>
    <message>
        <source>1. I have pain in my ankle</source>
        <translation>1. Tengo dolor en el tobillo</translation>
    </message>
    <message>
        <source>Never</source>
        <translation>Nunca</translation>
    </message>
    <message>
        <source>During sport</source>
        <translation>Durante el deporte</translation>
    </message>
    <message>
        <source>Running on uneven surfaces</source>
        <translation>Al correr sobre superficies irregulares</translation>
    </message>
    <message>
        <source>Running on level surfaces</source>
        <translation>Al correr sobre superficies llanas</translation>
    </message>
    <message>
        <source>Walking on uneven surfaces</source>
        <translation>Al caminar sobre superficies irregulares</translation>
    </message>
    <message>
        <source>Walking on level surfaces</source>
        <translation>Al caminar sobre superficies llanas</translation>
    </message>
    <message>
        <source>2. My ankle feels UNSTABLE</source>
        <translation>2. Siento el tobillo INESTABLE</translation>
    </message>
    <message>
        <source>Sometimes during sport (not every time)</source>
        <translation>A veces durante el deporte (no siempre)</translation>
    </message>
    <message>
        <source>Frequently during sport (every time)</source>
        <translation>Con frecuencia durante el deporte (siempre)</translation>
    </message>
    <message>
        <source>Sometimes during daily activity</source>
        <translation>A veces en la actividad diaria</translation>
    </message>
    <message>
        <source>Frequently during daily activity</source>
        <translation>Con frecuencia en la actividad diaria</translation>
    </message>
    <message>
        <source>3. When I make SHARP turns, my ankle feels UNSTABLE</source>
        <translation>3. Cuando hago giros BRUSCOS, siento el tobillo INESTABLE</translation>
    </message>
    <message>
        <source>Sometimes when running</source>
        <translation>A veces al correr</translation>
    </message>
    <message>
        <source>Often when running</source>
        <translation>A menudo al correr</translation>
    </message>
    <message>
        <source>When walking</source>
        <translation>Al caminar</translation>
    </message>
    <message>
        <source>4. When going down the stairs, my ankle feels UNSTABLE</source>
        <translation>4. Al bajar las escaleras, siento el tobillo INESTABLE</translation>
    </message>
    <message>
        <source>If I go fast</source>
        <translation>Si voy deprisa</translation>
    </message>
    <message>
        <source>Occasionally</source>
        <translation>Ocasionalmente</translation>
    </message>
    <message>
        <source>Always</source>
        <translation>Siempre</translation>
    </message>
    <message>
        <source>5. My ankle feels UNSTABLE when standing on ONE leg</source>
        <translation>5. Siento el tobillo INESTABLE al apoyarme sobre UNA pierna</translation>
    </message>
    <message>
        <source>On the ball of my foot</source>
        <translation>Sobre la parte delantera del pie</translation>
    </message>
    <message>
        <source>With my foot flat</source>
        <translation>Con el pie plano en el suelo</translation>
    </message>
    <message>
        <source>6. My ankle feels UNSTABLE when</source>
        <translation>6. Siento el tobillo INESTABLE cuando</translation>
    </message>
    <message>
        <source>I hop from side to side</source>
        <translation>Salto a la pata coja de un lado a otro</translation>
    </message>
    <message>
        <source>I hop on the spot</source>
        <translation>Salto a la pata coja en el sitio</translation>
    </message>
    <message>
        <source>When I jump</source>
        <translation>Salto</translation>
    </message>
    <message>
        <source>7. My ankle feels UNSTABLE when</source>
        <translation>7. Siento el tobillo INESTABLE cuando</translation>
    </message>
    <message>
        <source>I run on uneven surfaces</source>
        <translation>Corro sobre superficies irregulares</translation>
    </message>
    <message>
        <source>I jog on uneven surfaces</source>
        <translation>Troto sobre superficies irregulares</translation>
    </message>
    <message>
        <source>I walk on uneven surfaces</source>
        <translation>Camino sobre superficies irregulares</translation>
    </message>
    <message>
        <source>I walk on a flat surface</source>
        <translation>Camino sobre una superficie llana</translation>
    </message>
    <message>
        <source>8. TYPICALLY, when I start to roll over (or &quot;twist&quot;) on my ankle, I can stop it</source>
        <translation>8. NORMALMENTE, cuando empiezo a torcerme el tobillo, puedo evitarlo</translation>
    </message>
    <message>
        <source>Immediately</source>
        <translation>De inmediato</translation>
    </message>
    <message>
        <source>Often</source>
        <translation>A menudo</translation>
    </message>
    <message>
        <source>Sometimes</source>
        <translation>A veces</translation>
    </message>
    <message>
        <source>I have never rolled over on my ankle</source>
        <translation>Nunca me he torcido el tobillo</translation>
    </message>
    <message>
        <source>9. After a TYPICAL incident of my ankle rolling over, my ankle returns to &quot;normal&quot;</source>
        <translation>9. Tras una torcedura TÍPICA, mi tobillo vuelve a la &quot;normalidad&quot;</translation>
    </message>
    <message>
        <source>Almost immediately</source>
        <translation>Casi de inmediato</translation>
    </message>
    <message>
        <source>Less than one day</source>
        <translation>En menos de un día</translation>
    </message>
    <message>
        <source>1-2 days</source>
        <translation>En 1-2 días</translation>
    </message>
    <message>
        <source>More than 2 days</source>
        <translation>En más de 2 días</translation>
    </message>
    <message>
        <source>Ankle</source>
        <translation>Tobillo</translation>
    </message>
    <message>
        <source>Left ankle</source>
        <translation>Tobillo izquierdo</translation>
    </message>
    <message>
        <source>Right ankle</source>
        <translation>Tobillo derecho</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Elegir…</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notas</translation>
    </message>
    <message>
        <source>Record CA&amp;IT</source>
        <translation>Registrar &amp;CAIT</translation>
    </message>
    <message numerus="yes">
        <source>%n item(s) still to answer.</source>
        <translation>
            <numerusform>Falta %n ítem por responder.</numerusform>
            <numerusform>Faltan %n ítems por responder.</numerusform>
        </translation>
    </message>
    <message>
        <source>CAIT %1/30: %2 or less suggests functional ankle instability (Wright et al. 2014; Hiller et al. 2006 used 27).</source>
        <translation>CAIT %1/30: %2 o menos sugiere inestabilidad funcional del tobillo (Wright et al. 2014; Hiller et al. 2006 usaron 27).</translation>
    </message>
    <message>
        <source>CAIT %1/30: above %2, no functional instability suggested.</source>
        <translation>CAIT %1/30: por encima de %2, no sugiere inestabilidad funcional.</translation>
    </message>
</context>
<context>
    <name>talus::ui::ClinicalLabels</name>
    <message>
        <source>Abduction / adduction</source>
        <translation>Abducción / aducción</translation>
    </message>
    <message>
        <source>Dorsiflexion / plantarflexion</source>
        <translation>Dorsiflexión / flexión plantar</translation>
    </message>
    <message>
        <source>Eversion / inversion</source>
        <translation>Eversión / inversión</translation>
    </message>
    <message>
        <source>Abduction</source>
        <translation>Abducción</translation>
    </message>
    <message>
        <source>Dorsiflexion</source>
        <translation>Dorsiflexión</translation>
    </message>
    <message>
        <source>Eversion</source>
        <translation>Eversión</translation>
    </message>
    <message>
        <source>Adduction</source>
        <translation>Aducción</translation>
    </message>
    <message>
        <source>Plantarflexion</source>
        <translation>Flexión plantar</translation>
    </message>
    <message>
        <source>Inversion</source>
        <translation>Inversión</translation>
    </message>
    <message>
        <source>0.0° (neutral)</source>
        <translation>0.0° (neutra)</translation>
    </message>
    <message>
        <source>%1° %2</source>
        <translation>%1° de %2</translation>
    </message>
    <message>
        <source>%1° to %2°</source>
        <translation>%1° a %2°</translation>
    </message>
    <message>
        <source>The pose is not a number (NaN or infinite angle).</source>
        <translation>La postura no es un número (ángulo NaN o infinito).</translation>
    </message>
    <message>
        <source>Leg %1 would be %2 mm long, %3 mm shorter than its shortest stroke (%4 mm).</source>
        <translation>El actuador %1 mediría %2 mm, %3 mm menos que su carrera mínima (%4 mm).</translation>
    </message>
    <message>
        <source>Leg %1 would be %2 mm long, %3 mm beyond its longest stroke (%4 mm).</source>
        <translation>El actuador %1 mediría %2 mm, %3 mm más que su carrera máxima (%4 mm).</translation>
    </message>
    <message>
        <source>The base joint of leg %1 would bend %2°, beyond its limit of %3°.</source>
        <translation>La articulación de la base del actuador %1 se doblaría %2°, más que su límite de %3°.</translation>
    </message>
    <message>
        <source>The platform joint of leg %1 would bend %2°, beyond its limit of %3°.</source>
        <translation>La articulación de la plataforma del actuador %1 se doblaría %2°, más que su límite de %3°.</translation>
    </message>
</context>
<context>
    <name>talus::ui::ComposerScreen</name>
    <message>
        <source>Exercise</source>
        <translation>Ejercicio</translation>
    </message>
    <message>
        <source>Checking every pose…</source>
        <translation>Comprobando cada postura…</translation>
    </message>
    <message>
        <source>Protocol templates shipped with the console</source>
        <translation>Plantillas de protocolo incluidas con la consola</translation>
    </message>
    <message>
        <source>New empty plan</source>
        <translation>Nuevo plan vacío</translation>
    </message>
    <message>
        <source>Plans saved for this patient</source>
        <translation>Planes guardados para este paciente</translation>
    </message>
    <message>
        <source>Open plan</source>
        <translation>Abrir plan</translation>
    </message>
    <message>
        <source>Plans (*.json)</source>
        <translation>Planes (*.json)</translation>
    </message>
    <message>
        <source>Save plan</source>
        <translation>Guardar plan</translation>
    </message>
    <message>
        <source>Warm-up</source>
        <translation>Calentamiento</translation>
    </message>
    <message>
        <source> reps</source>
        <translation> rep.</translation>
    </message>
    <message>
        <source> % of range</source>
        <translation> % del rango</translation>
    </message>
    <message>
        <source>Plan name</source>
        <translation>Nombre del plan</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>Frecuencia</translation>
    </message>
    <message>
        <source>Glide speed between exercises</source>
        <translation>Velocidad de transición entre ejercicios</translation>
    </message>
    <message>
        <source>Exercises</source>
        <translation>Ejercicios</translation>
    </message>
    <message>
        <source>Whole session</source>
        <translation>Sesión completa</translation>
    </message>
    <message>
        <source>This plan is now the one the Run screen will play.</source>
        <translation>Este plan es ahora el que reproducirá la pantalla Ejecución.</translation>
    </message>
    <message>
        <source>%1 (cannot be read)</source>
        <translation>%1 (no se puede leer)</translation>
    </message>
    <message>
        <source>The patient&apos;s plans cannot be read: %1</source>
        <translation>No se pueden leer los planes del paciente: %1</translation>
    </message>
    <message>
        <source>Choose a template first.</source>
        <translation>Elija primero una plantilla.</translation>
    </message>
    <message>
        <source>Saved to %1.</source>
        <translation>Guardado en %1.</translation>
    </message>
    <message>
        <source>Choose a patient on the Patients screen first.</source>
        <translation>Elija primero un paciente en la pantalla Pacientes.</translation>
    </message>
    <message>
        <source>Saved for %1.</source>
        <translation>Guardado para %1.</translation>
    </message>
    <message>
        <source>No database is open.</source>
        <translation>No hay ninguna base de datos abierta.</translation>
    </message>
    <message>
        <source>Change %1</source>
        <translation>Cambiar %1</translation>
    </message>
    <message>
        <source>Add exercise</source>
        <translation>Añadir ejercicio</translation>
    </message>
    <message>
        <source>Duplicate exercise %1</source>
        <translation>Duplicar el ejercicio %1</translation>
    </message>
    <message>
        <source>The 3D view cannot play this plan: %1</source>
        <translation>La vista 3D no puede reproducir este plan: %1</translation>
    </message>
    <message>
        <source>%1 long, %2 poses checked in %3 ms.</source>
        <translation>Dura %1; %2 posturas comprobadas en %3 ms.</translation>
    </message>
    <message>
        <source>Every pose is valid.</source>
        <translation>Todas las posturas son válidas.</translation>
    </message>
    <message numerus="yes">
        <source>%n invalid stretch(es): click a red band to see why.</source>
        <translation>
            <numerusform>%n tramo no válido: haga clic en una banda roja para ver el motivo.</numerusform>
            <numerusform>%n tramos no válidos: haga clic en una banda roja para ver el motivo.</numerusform>
        </translation>
    </message>
    <message>
        <source>Apply fix: %1</source>
        <translation>Aplicar corrección: %1</translation>
    </message>
    <message>
        <source>The suggested fix cannot be applied: %1</source>
        <translation>No se puede aplicar la corrección sugerida: %1</translation>
    </message>
    <message>
        <source>Remove exercise %1</source>
        <translation>Quitar el ejercicio %1</translation>
    </message>
    <message>
        <source>Move exercise %1 to %2</source>
        <translation>Mover el ejercicio %1 a %2</translation>
    </message>
    <message>
        <source>Change %1 of exercise %2</source>
        <translation>Cambiar %1 del ejercicio %2</translation>
    </message>
    <message>
        <source>Start from &amp;template</source>
        <translation>Empezar desde &amp;plantilla</translation>
    </message>
    <message>
        <source>&amp;New empty plan</source>
        <translation>&amp;Nuevo plan vacío</translation>
    </message>
    <message>
        <source>&amp;Open file…</source>
        <translation>&amp;Abrir archivo…</translation>
    </message>
    <message>
        <source>&amp;Save file…</source>
        <translation>&amp;Guardar archivo…</translation>
    </message>
    <message>
        <source>Op&amp;en</source>
        <translation>Abri&amp;r</translation>
    </message>
    <message>
        <source>Save for &amp;patient</source>
        <translation>Guardar para el pa&amp;ciente</translation>
    </message>
    <message>
        <source>Un&amp;do</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>R&amp;ehacer</translation>
    </message>
    <message>
        <source>&amp;Add</source>
        <translation>Añad&amp;ir</translation>
    </message>
    <message>
        <source>Dup&amp;licate</source>
        <translation>D&amp;uplicar</translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation>&amp;Quitar</translation>
    </message>
    <message>
        <source>&amp;Up</source>
        <translation>&amp;Subir</translation>
    </message>
    <message>
        <source>Do&amp;wn</source>
        <translation>&amp;Bajar</translation>
    </message>
    <message>
        <source>Apply suggested &amp;fix</source>
        <translation>Ap&amp;licar la corrección sugerida</translation>
    </message>
    <message>
        <source>Use t&amp;his plan for the run</source>
        <translation>Usar es&amp;te plan para la ejecución</translation>
    </message>
    <message>
        <source>The plan was not saved.</source>
        <translation>El plan no se ha guardado.</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Cambios sin guardar</translation>
    </message>
    <message>
        <source>The plan “%1” has changes that are not saved.</source>
        <translation>El plan «%1» tiene cambios sin guardar.</translation>
    </message>
    <message>
        <source>Save them before the plan is replaced?</source>
        <translation>¿Guardarlos antes de sustituir el plan?</translation>
    </message>
    <message numerus="yes">
        <source>%n limit(s) broken at once here:</source>
        <translation>
            <numerusform>Aquí se supera %n límite a la vez:</numerusform>
            <numerusform>Aquí se superan %n límites a la vez:</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Guardar</translation>
    </message>
    <message>
        <source>&amp;Discard</source>
        <translation>&amp;Descartar</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Cancelar</translation>
    </message>
    <message>
        <source>Hide details</source>
        <translation>Ocultar detalles</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Detalles</translation>
    </message>
    <message>
        <source>Leg lengths</source>
        <translation>Longitud de los actuadores</translation>
    </message>
    <message>
        <source>Actuator force</source>
        <translation>Fuerza de los actuadores</translation>
    </message>
    <message>
        <source>Ankle shift</source>
        <translation>Desplazamiento del tobillo</translation>
    </message>
    <message>
        <source>hardest-working actuator</source>
        <translation>actuador más cargado</translation>
    </message>
    <message>
        <source>actuators&apos; rating</source>
        <translation>fuerza nominal de los actuadores</translation>
    </message>
    <message>
        <source>over the rating</source>
        <translation>por encima de la nominal</translation>
    </message>
    <message>
        <source>force (N)</source>
        <translation>fuerza (N)</translation>
    </message>
    <message>
        <source>The force the most loaded actuator needs to move and hold the foot at each moment of the session (the foot&apos;s and the platform&apos;s weight, and the ankle resisting the movement), against what the actuators are rated for.</source>
        <translation>La fuerza que necesita el actuador más cargado para mover y sostener el pie en cada momento de la sesión (el peso del pie y de la plataforma, y la resistencia del tobillo al movimiento), frente a la fuerza nominal de los actuadores.</translation>
    </message>
    <message>
        <source>ankle carried off its axis</source>
        <translation>tobillo desplazado de su eje</translation>
    </message>
    <message>
        <source>most the strap and shank take</source>
        <translation>máximo que admiten la correa y la pierna</translation>
    </message>
    <message>
        <source>beyond it</source>
        <translation>por encima del máximo</translation>
    </message>
    <message>
        <source>shift (cm)</source>
        <translation>desplazamiento (cm)</translation>
    </message>
    <message>
        <source>The platform turns about a point below the foot, the ankle about its own axis above the plate: the strapped foot is carried this far from where the ankle&apos;s axis is at rest.</source>
        <translation>La plataforma gira alrededor de un punto bajo el pie y el tobillo alrededor de su propio eje, sobre la placa: el pie sujeto se desplaza esta distancia desde donde está el eje del tobillo en reposo.</translation>
    </message>
</context>
<context>
    <name>talus::ui::ConsoleSession</name>
    <message>
        <source>admin</source>
        <translation>administrador</translation>
    </message>
    <message>
        <source>therapist</source>
        <translation>terapeuta</translation>
    </message>
    <message>
        <source>Locked: %1 (%2)</source>
        <translation>Bloqueada: %1 (%2)</translation>
    </message>
    <message>
        <source>Logged in: %1 (%2)</source>
        <translation>Sesión iniciada: %1 (%2)</translation>
    </message>
    <message>
        <source>Nobody is logged in</source>
        <translation>Nadie ha iniciado sesión</translation>
    </message>
    <message>
        <source>No user accounts: anyone here sees and changes every patient</source>
        <translation>Sin cuentas de usuario: cualquiera aquí ve y cambia todos los pacientes</translation>
    </message>
    <message>
        <source>The account %1 was disabled by an admin (on this console or another), and was logged out.</source>
        <translation>Un administrador desactivó la cuenta %1 (en esta consola o en otra), y se cerró su sesión.</translation>
    </message>
</context>
<context>
    <name>talus::ui::CornerEmergencyStop</name>
    <message>
        <source>EMERGENCY STOP (Space or Esc)</source>
        <translation>PARADA DE EMERGENCIA (Espacio o Esc)</translation>
    </message>
</context>
<context>
    <name>talus::ui::DeviceActivityIndicator</name>
    <message>
        <source>⚠ Halted: check the patient, then acknowledge on the Run screen</source>
        <translation>⚠ Detenida: revise al paciente y confirme en la pantalla Ejecución</translation>
    </message>
    <message>
        <source>Go to the Run screen</source>
        <translation>Ir a la pantalla Ejecución</translation>
    </message>
    <message>
        <source>● Run in progress</source>
        <translation>● Ejecución en curso</translation>
    </message>
    <message>
        <source>● Homing</source>
        <translation>● Buscando el origen</translation>
    </message>
    <message>
        <source>⚠ STOP NOT CONFIRMED: use the platform&apos;s hardware emergency stop</source>
        <translation>⚠ PARADA NO CONFIRMADA: use la parada de emergencia física de la plataforma</translation>
    </message>
</context>
<context>
    <name>talus::ui::DialogGuard</name>
    <message>
        <source>Not while the device can move: that window would wait for an answer and block the on-screen EMERGENCY STOP. Do it once the run or the homing move has ended.</source>
        <translation>No mientras el dispositivo puede moverse: esa ventana esperaría una respuesta y bloquearía el botón PARADA DE EMERGENCIA de la pantalla. Hágalo cuando la ejecución o la búsqueda del origen hayan terminado.</translation>
    </message>
</context>
<context>
    <name>talus::ui::ExerciseEditor</name>
    <message>
        <source>Peak speed</source>
        <translation>Velocidad máxima</translation>
    </message>
    <message>
        <source>What the patient should feel, cues, ...</source>
        <translation>Lo que debe sentir el paciente, indicaciones, ...</translation>
    </message>
    <message>
        <source>Movement</source>
        <translation>Movimiento</translation>
    </message>
    <message>
        <source>Repetitions</source>
        <translation>Repeticiones</translation>
    </message>
    <message>
        <source>Hold at each end</source>
        <translation>Pausa en cada extremo</translation>
    </message>
    <message>
        <source>Rest afterwards</source>
        <translation>Descanso después</translation>
    </message>
    <message>
        <source>Motion</source>
        <translation>Perfil de movimiento</translation>
    </message>
    <message>
        <source>Acceleration</source>
        <translation>Aceleración</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notas</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Desde</translation>
    </message>
    <message>
        <source>To</source>
        <translation>Hasta</translation>
    </message>
    <message>
        <source>to</source>
        <translation>a</translation>
    </message>
    <message>
        <source>Dorsiflexion (+) / plantarflexion (−)</source>
        <translation>Dorsiflexión (+) / flexión plantar (−)</translation>
    </message>
    <message>
        <source>Eversion (+) / inversion (−)</source>
        <translation>Eversión (+) / inversión (−)</translation>
    </message>
    <message>
        <source>Abduction (°)</source>
        <translation>Abducción (°)</translation>
    </message>
    <message>
        <source>Dorsiflexion (°)</source>
        <translation>Dorsiflexión (°)</translation>
    </message>
    <message>
        <source>Eversion (°)</source>
        <translation>Eversión (°)</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Tiempo (s)</translation>
    </message>
    <message>
        <source>Add pose</source>
        <translation>Añadir postura</translation>
    </message>
    <message>
        <source>Remove pose</source>
        <translation>Quitar postura</translation>
    </message>
    <message>
        <source>Not a number</source>
        <translation>No es un número</translation>
    </message>
</context>
<context>
    <name>talus::ui::FaultBanner</name>
    <message>
        <source>Dismiss</source>
        <translation>Descartar</translation>
    </message>
</context>
<context>
    <name>talus::ui::FirstAdminPanel</name>
    <message>
        <source>User accounts</source>
        <translation>Cuentas de usuario</translation>
    </message>
    <message>
        <source>This database has no user accounts yet. Create its admin account now: from then on the console asks who is working, locks when left idle, and records who made each plan, assessment and run.
Without accounts the console works as before: anyone at this computer sees and changes every patient, and nothing records who did it.</source>
        <translation>Esta base de datos aún no tiene cuentas de usuario. Cree ahora su cuenta de administrador: desde entonces la consola pregunta quién trabaja, se bloquea cuando queda sin uso y registra quién hizo cada plan, evaluación y ejecución.
Sin cuentas la consola funciona como antes: cualquiera en este ordenador ve y cambia todos los pacientes, y nada registra quién lo hizo.</translation>
    </message>
    <message>
        <source>Admin&apos;s user name</source>
        <translation>Nombre de usuario del administrador</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Contraseña</translation>
    </message>
    <message>
        <source>Password again</source>
        <translation>Repita la contraseña</translation>
    </message>
    <message>
        <source>Create admin and log in</source>
        <translation>Crear administrador e iniciar sesión</translation>
    </message>
    <message>
        <source>Use without accounts</source>
        <translation>Usar sin cuentas</translation>
    </message>
    <message>
        <source>No database is open: no account can be made.</source>
        <translation>No hay ninguna base de datos abierta: no se puede crear ninguna cuenta.</translation>
    </message>
    <message>
        <source>The two passwords differ; nothing was changed.</source>
        <translation>Las dos contraseñas no coinciden; no se cambió nada.</translation>
    </message>
    <message>
        <source>No account was made: %1</source>
        <translation>No se creó ninguna cuenta: %1</translation>
    </message>
</context>
<context>
    <name>talus::ui::JogPanel</name>
    <message>
        <source>▲ Dorsiflexion</source>
        <translation>▲ Flexión dorsal</translation>
    </message>
    <message>
        <source>▼ Plantarflexion</source>
        <translation>▼ Flexión plantar</translation>
    </message>
    <message>
        <source>▶ Eversion</source>
        <translation>▶ Eversión</translation>
    </message>
    <message>
        <source>◀ Inversion</source>
        <translation>◀ Inversión</translation>
    </message>
    <message>
        <source>⇞ Abduction</source>
        <translation>⇞ Abducción</translation>
    </message>
    <message>
        <source>⇟ Adduction</source>
        <translation>⇟ Aducción</translation>
    </message>
    <message>
        <source>Jog and measure the range</source>
        <translation>Movimiento manual y medida del rango</translation>
    </message>
    <message>
        <source>Jog speed</source>
        <translation>Velocidad manual</translation>
    </message>
    <message>
        <source>Hold to move (%1 while the jog runs); let go to stop.</source>
        <translation>Mantener pulsado para mover (%1 durante el movimiento manual); soltar para parar.</translation>
    </message>
    <message>
        <source>Mark</source>
        <translation>Marcar</translation>
    </message>
    <message>
        <source>Save as assessment</source>
        <translation>Guardar valoración</translation>
    </message>
    <message>
        <source>Record the marks as the patient&apos;s range of motion, measured on the device</source>
        <translation>Registrar las marcas como el rango de movimiento del paciente, medido en el dispositivo</translation>
    </message>
    <message>
        <source>Actuator %1 longer</source>
        <translation>Actuador %1 más largo</translation>
    </message>
    <message>
        <source>Actuator %1 shorter</source>
        <translation>Actuador %1 más corto</translation>
    </message>
    <message>
        <source>End &amp;jog</source>
        <translation>Termi&amp;nar</translation>
    </message>
    <message>
        <source>&amp;Jog</source>
        <translation>Mo&amp;ver a mano</translation>
    </message>
    <message>
        <source>%1: marked at %2° (measured).</source>
        <translation>%1: marcado en %2° (medido).</translation>
    </message>
    <message>
        <source>Recorded as the patient&apos;s range of motion, measured on the device at %1°/s. Plans for this patient are now checked against it.</source>
        <translation>Registrado como el rango de movimiento del paciente, medido en el dispositivo a %1°/s. Los planes de este paciente se comprueban ahora con él.</translation>
    </message>
    <message>
        <source>Jog speed: how fast a held direction turns the foot</source>
        <translation>Velocidad manual: lo rápido que un sentido pulsado gira el pie</translation>
    </message>
    <message>
        <source>Home first if needed</source>
        <translation>Ir al inicio si falta</translation>
    </message>
    <message>
        <source>Only with the foot off the platform: a device that is not homed and holding is reset and homed before the jog. Leave this off with the foot strapped.</source>
        <translation>Solo sin el pie en la plataforma: un dispositivo que no está en su posición inicial y sujeto se reinicia y va a la posición inicial antes del movimiento. Déjelo desmarcado con el pie sujeto.</translation>
    </message>
    <message>
        <source>Where the patient says stop: the measured angle becomes the limit of the direction being jogged (%1)</source>
        <translation>Donde el paciente dice basta: el ángulo medido pasa a ser el límite del sentido que se mueve (%1)</translation>
    </message>
    <message>
        <source>Service</source>
        <translation>Servicio</translation>
    </message>
    <message>
        <source>One actuator at a time, for service, in place of the foot&apos;s directions</source>
        <translation>Un actuador cada vez, para mantenimiento, en lugar de los sentidos del pie</translation>
    </message>
</context>
<context>
    <name>talus::ui::KeyBindingTableModel</name>
    <message>
        <source>Where</source>
        <translation>Dónde</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>Teclas</translation>
    </message>
    <message>
        <source>What it does</source>
        <translation>Qué hace</translation>
    </message>
</context>
<context>
    <name>talus::ui::KeyBindings</name>
    <message>
        <source>Every screen</source>
        <translation>Todas las pantallas</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Pacientes</translation>
    </message>
    <message>
        <source>Composer</source>
        <translation>Compositor</translation>
    </message>
    <message>
        <source>Composer, 3D view, Replay and progress</source>
        <translation>Compositor, Vista 3D, Repetición y progreso</translation>
    </message>
    <message>
        <source>3D view</source>
        <translation>Vista 3D</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Ejecución</translation>
    </message>
    <message>
        <source>Replay and progress</source>
        <translation>Repetición y progreso</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Configuración</translation>
    </message>
    <message>
        <source>Show Patients</source>
        <translation>Mostrar Pacientes</translation>
    </message>
    <message>
        <source>Show Composer</source>
        <translation>Mostrar Compositor</translation>
    </message>
    <message>
        <source>Show 3D view</source>
        <translation>Mostrar Vista 3D</translation>
    </message>
    <message>
        <source>Show Run</source>
        <translation>Mostrar Ejecución</translation>
    </message>
    <message>
        <source>Show Replay and progress</source>
        <translation>Mostrar Repetición y progreso</translation>
    </message>
    <message>
        <source>Show Workspace</source>
        <translation>Mostrar Espacio de trabajo</translation>
    </message>
    <message>
        <source>Show Settings</source>
        <translation>Mostrar Configuración</translation>
    </message>
    <message>
        <source>This list of keys</source>
        <translation>Esta lista de teclas</translation>
    </message>
    <message>
        <source>Search the patients</source>
        <translation>Buscar pacientes</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>Nuevo paciente</translation>
    </message>
    <message>
        <source>Save the patient (Enter in the patient&apos;s fields)</source>
        <translation>Guardar el paciente (Intro en sus campos)</translation>
    </message>
    <message>
        <source>Record the assessment (Enter in its fields)</source>
        <translation>Registrar la evaluación (Intro en sus campos)</translation>
    </message>
    <message>
        <source>Start from the chosen template</source>
        <translation>Empezar desde la plantilla elegida</translation>
    </message>
    <message>
        <source>New empty plan</source>
        <translation>Nuevo plan vacío</translation>
    </message>
    <message>
        <source>Open a plan file</source>
        <translation>Abrir un archivo de plan</translation>
    </message>
    <message>
        <source>Save the plan to a file</source>
        <translation>Guardar el plan en un archivo</translation>
    </message>
    <message>
        <source>Open the chosen plan of the patient</source>
        <translation>Abrir el plan elegido del paciente</translation>
    </message>
    <message>
        <source>Save the plan for the patient</source>
        <translation>Guardar el plan para el paciente</translation>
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
        <source>Add an exercise after the chosen one</source>
        <translation>Añadir un ejercicio tras el elegido</translation>
    </message>
    <message>
        <source>Duplicate the chosen exercise</source>
        <translation>Duplicar el ejercicio elegido</translation>
    </message>
    <message>
        <source>Remove the chosen exercise</source>
        <translation>Quitar el ejercicio elegido</translation>
    </message>
    <message>
        <source>Move the chosen exercise up</source>
        <translation>Subir el ejercicio elegido</translation>
    </message>
    <message>
        <source>Move the chosen exercise down</source>
        <translation>Bajar el ejercicio elegido</translation>
    </message>
    <message>
        <source>Apply the suggested fix of the chosen violation</source>
        <translation>Aplicar la corrección sugerida del tramo elegido</translation>
    </message>
    <message>
        <source>Use this plan for the run</source>
        <translation>Usar este plan para la ejecución</translation>
    </message>
    <message>
        <source>Play or pause the preview</source>
        <translation>Reproducir o pausar la vista previa</translation>
    </message>
    <message>
        <source>Open a plan file to play</source>
        <translation>Abrir un archivo de plan para reproducirlo</translation>
    </message>
    <message>
        <source>Back to neutral</source>
        <translation>Volver a la posición neutra</translation>
    </message>
    <message>
        <source>Home the device</source>
        <translation>Llevar el dispositivo al origen</translation>
    </message>
    <message>
        <source>Start the run</source>
        <translation>Iniciar la ejecución</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Reanudar</translation>
    </message>
    <message>
        <source>Stop (slow down, back to neutral)</source>
        <translation>Detener (frenar y volver a la posición neutra)</translation>
    </message>
    <message>
        <source>Acknowledge a stop, once the patient is checked</source>
        <translation>Confirmar una parada, una vez revisado el paciente</translation>
    </message>
    <message>
        <source>Export the run to CSV</source>
        <translation>Exportar la ejecución a CSV</translation>
    </message>
    <message>
        <source>Session report (PDF)</source>
        <translation>Informe de la sesión (PDF)</translation>
    </message>
    <message>
        <source>Apply the settings</source>
        <translation>Aplicar la configuración</translation>
    </message>
    <message>
        <source>Pain: slow to a hold and log the pose (during a run)</source>
        <translation>Dolor: frenar hasta detenerse y registrar la posición (durante una ejecución)</translation>
    </message>
    <message>
        <source>Every screen with a 3D view</source>
        <translation>Toda pantalla con vista 3D</translation>
    </message>
    <message>
        <source>Camera from the front</source>
        <translation>Cámara de frente</translation>
    </message>
    <message>
        <source>Camera from the side</source>
        <translation>Cámara de lado</translation>
    </message>
    <message>
        <source>Camera from above</source>
        <translation>Cámara desde arriba</translation>
    </message>
    <message>
        <source>Free orbit (drag to turn the view)</source>
        <translation>Órbita libre (arrastrar para girar la vista)</translation>
    </message>
    <message>
        <source>Show or hide the reachable envelope</source>
        <translation>Mostrar u ocultar la envolvente alcanzable</translation>
    </message>
    <message>
        <source>Slower: 5 % less of the plan&apos;s speed</source>
        <translation>Más lento: un 5 % menos de la velocidad del plan</translation>
    </message>
    <message>
        <source>Faster: 5 % more, up to the plan&apos;s own speed</source>
        <translation>Más rápido: un 5 % más, hasta la velocidad del propio plan</translation>
    </message>
    <message>
        <source>Choose the database file</source>
        <translation>Elegir el archivo de la base de datos</translation>
    </message>
    <message>
        <source>Choose a device profile file</source>
        <translation>Elegir un archivo de perfil del dispositivo</translation>
    </message>
    <message>
        <source>Start or end a jog</source>
        <translation>Empezar o terminar un movimiento manual</translation>
    </message>
    <message>
        <source>Hold to jog toward dorsiflexion (while a jog runs)</source>
        <translation>Mantener pulsado para mover hacia flexión dorsal (durante un movimiento manual)</translation>
    </message>
    <message>
        <source>Hold to jog toward plantarflexion (while a jog runs)</source>
        <translation>Mantener pulsado para mover hacia flexión plantar (durante un movimiento manual)</translation>
    </message>
    <message>
        <source>Hold to jog toward eversion (while a jog runs)</source>
        <translation>Mantener pulsado para mover hacia eversión (durante un movimiento manual)</translation>
    </message>
    <message>
        <source>Hold to jog toward inversion (while a jog runs)</source>
        <translation>Mantener pulsado para mover hacia inversión (durante un movimiento manual)</translation>
    </message>
    <message>
        <source>Hold to jog toward abduction (while a jog runs)</source>
        <translation>Mantener pulsado para mover hacia abducción (durante un movimiento manual)</translation>
    </message>
    <message>
        <source>Hold to jog toward adduction (while a jog runs)</source>
        <translation>Mantener pulsado para mover hacia aducción (durante un movimiento manual)</translation>
    </message>
    <message>
        <source>Mark the range where the patient says stop, in the direction last jogged</source>
        <translation>Marcar el rango donde el paciente dice basta, en el último sentido movido</translation>
    </message>
    <message>
        <source>Emergency stop while the device can move: Esc always, Space whenever the focus is not in a text field (there it types a space)</source>
        <translation>Parada de emergencia mientras el dispositivo puede moverse: Esc siempre; Espacio siempre que el foco no esté en un campo de texto (allí escribe un espacio)</translation>
    </message>
</context>
<context>
    <name>talus::ui::KeyboardHelp</name>
    <message>
        <source>Keyboard</source>
        <translation>Teclado</translation>
    </message>
    <message>
        <source>Every action has a key. A screen&apos;s keys work while that screen is shown; Tab and Shift+Tab move between fields and buttons, Space or Enter presses the button that has the focus, and an underlined letter with Alt presses that button.</source>
        <translation>Cada acción tiene una tecla. Las teclas de una pantalla funcionan mientras esa pantalla está a la vista; Tab y Mayús+Tab pasan de un campo o botón al siguiente, Espacio o Intro pulsa el botón que tiene el foco, y Alt con la letra subrayada pulsa ese botón.</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Cerrar</translation>
    </message>
</context>
<context>
    <name>talus::ui::LegLengthChart</name>
    <message>
        <source>leg %1</source>
        <translation>actuador %1</translation>
    </message>
    <message>
        <source>measured (dotted)</source>
        <translation>medida (punteada)</translation>
    </message>
    <message>
        <source>stroke limits</source>
        <translation>límites de carrera</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tiempo (s)</translation>
    </message>
    <message>
        <source>length (mm)</source>
        <translation>longitud (mm)</translation>
    </message>
</context>
<context>
    <name>talus::ui::LockScreen</name>
    <message>
        <source>Log in to use the console.</source>
        <translation>Inicie sesión para usar la consola.</translation>
    </message>
    <message>
        <source>Locked after a while without use. %1, type your password to go on where you left off.</source>
        <translation>Bloqueada tras un tiempo sin uso. %1, escriba su contraseña para seguir donde lo dejó.</translation>
    </message>
    <message>
        <source>Log out (another user logs in)</source>
        <translation>Cerrar sesión (entra otro usuario)</translation>
    </message>
    <message>
        <source>EMERGENCY STOP
(Space or Esc)</source>
        <translation>PARADA DE EMERGENCIA
(Espacio o Esc)</translation>
    </message>
</context>
<context>
    <name>talus::ui::LoginPanel</name>
    <message>
        <source>User name</source>
        <translation>Nombre de usuario</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Contraseña</translation>
    </message>
    <message>
        <source>Log in</source>
        <translation>Iniciar sesión</translation>
    </message>
    <message>
        <source>No database is open: nobody can log in.</source>
        <translation>No hay ninguna base de datos abierta: nadie puede iniciar sesión.</translation>
    </message>
    <message>
        <source>Type your user name.</source>
        <translation>Escriba su nombre de usuario.</translation>
    </message>
    <message>
        <source>Not logged in: %1</source>
        <translation>No se inició sesión: %1</translation>
    </message>
</context>
<context>
    <name>talus::ui::MainWindow</name>
    <message>
        <source>Talus – ankle rehabilitation console</source>
        <translation>Talus – consola de rehabilitación de tobillo</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Pacientes</translation>
    </message>
    <message>
        <source>Composer</source>
        <translation>Compositor</translation>
    </message>
    <message>
        <source>3D view</source>
        <translation>Vista 3D</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Ejecución</translation>
    </message>
    <message>
        <source>Replay and progress</source>
        <translation>Repetición y progreso</translation>
    </message>
    <message>
        <source>Workspace</source>
        <translation>Espacio de trabajo</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Configuración</translation>
    </message>
    <message>
        <source>The plan “%1” cannot be played back: %2</source>
        <translation>No se puede reproducir el plan «%1»: %2</translation>
    </message>
    <message>
        <source>Device profile: %1 · Database: %2</source>
        <translation>Perfil de dispositivo: %1 · Base de datos: %2</translation>
    </message>
    <message>
        <source>actuator speed %1 → %2 m/s</source>
        <translation>velocidad del actuador %1 → %2 m/s</translation>
    </message>
    <message>
        <source>%1 down to %2 (%3 in use)</source>
        <translation>%1 hasta %2 (%3 en uso)</translation>
    </message>
    <message>
        <source>%1 up to %2 (%3 in use)</source>
        <translation>%1 hasta %2 (%3 en uso)</translation>
    </message>
    <message>
        <source>shortest leg %1 → %2 mm</source>
        <translation>longitud mínima del actuador %1 → %2 mm</translation>
    </message>
    <message>
        <source>longest leg %1 → %2 mm</source>
        <translation>longitud máxima del actuador %1 → %2 mm</translation>
    </message>
    <message>
        <source>the device profile “%1” allows more than “%2”, the one in use: %3. Make sure the device and the patients it treats can take that, then press Apply again to use it.</source>
        <translation>el perfil de dispositivo «%1» permite más que «%2», el que está en uso: %3. Asegúrese de que el dispositivo y los pacientes que trata lo admiten y luego pulse Aplicar otra vez para usarlo.</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>Ayuda</translation>
    </message>
    <message>
        <source>Keyboard…</source>
        <translation>Teclado…</translation>
    </message>
    <message>
        <source>there is no database at %1, and no new one was made. The database %2 stays open.</source>
        <translation>no hay ninguna base de datos en %1 y no se ha creado ninguna nueva. La base de datos %2 sigue abierta.</translation>
    </message>
    <message>
        <source>New clinic database?</source>
        <translation>¿Nueva base de datos de la clínica?</translation>
    </message>
    <message>
        <source>There is no clinic database at %1.</source>
        <translation>No hay ninguna base de datos de la clínica en %1.</translation>
    </message>
    <message>
        <source>Create a new, empty database there? The patients, plans and runs of %1 will not be in it. To correct the path, choose “Do not create”.</source>
        <translation>¿Crear allí una base de datos nueva y vacía? Los pacientes, planes y ejecuciones de %1 no estarán en ella. Para corregir la ruta, elija «No crear».</translation>
    </message>
    <message>
        <source>Create new database</source>
        <translation>Crear base de datos nueva</translation>
    </message>
    <message>
        <source>Do not create</source>
        <translation>No crear</translation>
    </message>
    <message>
        <source>none open (see Settings)</source>
        <translation>ninguna abierta (véase Configuración)</translation>
    </message>
    <message>
        <source>Create a new, empty database there? If the path is mistyped (--database) or the drive that holds the clinic&apos;s database is not mounted, choose “Quit”, put that right and start again.</source>
        <translation>¿Crear allí una base de datos nueva y vacía? Si la ruta está mal escrita (--database) o la unidad que guarda la base de datos de la clínica no está montada, elija «Salir», corríjalo y vuelva a empezar.</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Salir</translation>
    </message>
    <message>
        <source>only an admin may change the device profile (%1 is a therapist).</source>
        <translation>solo un administrador puede cambiar el perfil del dispositivo (%1 es terapeuta).</translation>
    </message>
    <message numerus="yes">
        <source>%n run log(s) wait outside the database (saved while it could not take them): import them in Settings, under “Run logs waiting outside the database”.</source>
        <translation>
            <numerusform>%n registro de ejecución espera fuera de la base de datos (guardado mientras ella no podía aceptarlo): impórtelo en Configuración, en «Registros de ejecución fuera de la base de datos».</numerusform>
            <numerusform>%n registros de ejecución esperan fuera de la base de datos (guardados mientras ella no podía aceptarlos): impórtelos en Configuración, en «Registros de ejecución fuera de la base de datos».</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n run log(s) saved outside the database while it could not take them were added to their runs (Settings says what each held).</source>
        <translation>
            <numerusform>%n registro de ejecución guardado fuera de la base de datos mientras ella no podía aceptarlo se añadió a su ejecución (Configuración dice lo que contenía).</numerusform>
            <numerusform>%n registros de ejecución guardados fuera de la base de datos mientras ella no podía aceptarlos se añadieron a sus ejecuciones (Configuración dice lo que contenía cada uno).</numerusform>
        </translation>
    </message>
    <message>
        <source>The audit trail of this database is not as this console saw it on %1: %2. Entries were removed or rewritten, or the database was restored from an older copy. This is now recorded in the trail; tell the clinic&apos;s admin.</source>
        <translation>El registro de auditoría de esta base de datos no es como esta consola lo vio el %1: %2. Se quitaron o reescribieron entradas, o la base de datos se restauró desde una copia más antigua. Queda anotado en el registro; avise al administrador de la clínica.</translation>
    </message>
    <message>
        <source>The audit trail of this database is broken at entry %1: %2. Tell the clinic&apos;s admin (talus-cli audit verify says the same).</source>
        <translation>El registro de auditoría de esta base de datos está roto en la entrada %1: %2. Avise al administrador de la clínica (talus-cli audit verify dice lo mismo).</translation>
    </message>
    <message>
        <source>The audit trail could not be checked against what this console saw of it: %1</source>
        <translation>No se pudo comprobar el registro de auditoría con lo que esta consola vio de él: %1</translation>
    </message>
    <message>
        <source>The console stays open</source>
        <translation>La consola sigue abierta</translation>
    </message>
    <message>
        <source>The console does not close while the device can move.</source>
        <translation>La consola no se cierra mientras el dispositivo puede moverse.</translation>
    </message>
    <message>
        <source>Closing now would halt the run or the homing move with the patient on the platform. Stop the run (Stop, or EMERGENCY STOP) or let it finish, check the patient, then close the console.</source>
        <translation>Cerrar ahora detendría la ejecución o la búsqueda del origen con el paciente en la plataforma. Detenga la ejecución (Detener, o PARADA DE EMERGENCIA) o deje que termine, revise al paciente y luego cierre la consola.</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>Aceptar</translation>
    </message>
</context>
<context>
    <name>talus::ui::OutcomeProgressChart</name>
    <message>
        <source>Pain and CAIT over time</source>
        <translation>Dolor y CAIT a lo largo del tiempo</translation>
    </message>
    <message>
        <source>date</source>
        <translation>fecha</translation>
    </message>
    <message>
        <source>pain (0-10)</source>
        <translation>dolor (0-10)</translation>
    </message>
    <message>
        <source>CAIT (0-30)</source>
        <translation>CAIT (0-30)</translation>
    </message>
    <message>
        <source>pain before the run</source>
        <translation>dolor antes de la ejecución</translation>
    </message>
    <message>
        <source>pain after the run</source>
        <translation>dolor después de la ejecución</translation>
    </message>
    <message>
        <source>CAIT, left ankle</source>
        <translation>CAIT, tobillo izquierdo</translation>
    </message>
    <message>
        <source>CAIT, right ankle</source>
        <translation>CAIT, tobillo derecho</translation>
    </message>
    <message>
        <source>CAIT %1: instability suggested</source>
        <translation>CAIT %1: sugiere inestabilidad</translation>
    </message>
    <message>
        <source>Pain button during the run</source>
        <translation>botón de dolor durante la ejecución</translation>
    </message>
    <message>
        <source>pain stop (reached the stop rule)</source>
        <translation>parada por dolor (alcanzó la regla de parada)</translation>
    </message>
</context>
<context>
    <name>talus::ui::PainPanel</name>
    <message>
        <source>abduction %1°, dorsiflexion %2°, eversion %3°</source>
        <translation>abducción %1°, dorsiflexión %2°, eversión %3°</translation>
    </message>
    <message>
        <source>Pai&amp;n: hold</source>
        <translation>Do&amp;lor: detener</translation>
    </message>
    <message>
        <source>The patient reports pain: the platform slows to a hold and the pose is logged</source>
        <translation>El paciente refiere dolor: la plataforma frena hasta detenerse y se registra la posición</translation>
    </message>
    <message>
        <source>Pain now (0-10)</source>
        <translation>Dolor ahora (0-10)</translation>
    </message>
    <message>
        <source>Record the ratin&amp;g</source>
        <translation>Re&amp;gistrar la valoración</translation>
    </message>
    <message>
        <source>Pain after the run (0-10)</source>
        <translation>Dolor después de la ejecución (0-10)</translation>
    </message>
    <message>
        <source>Record pain aft&amp;er</source>
        <translation>Registrar dolor al &amp;final</translation>
    </message>
    <message>
        <source>Stop rule: the session stops when pain reaches %1/10.</source>
        <translation>Regla de parada: la sesión se detiene cuando el dolor llega a %1/10.</translation>
    </message>
    <message>
        <source>No pain stop rule for this patient (set one on the Patients screen).</source>
        <translation>Este paciente no tiene regla de parada por dolor (se fija en la pantalla Pacientes).</translation>
    </message>
    <message>
        <source>Run %1 ended: ask the patient&apos;s pain now and record it as the pain after the run.</source>
        <translation>La ejecución %1 ha terminado: pregunte al paciente su dolor ahora y regístrelo como el dolor después de la ejecución.</translation>
    </message>
    <message>
        <source>No run is playing.</source>
        <translation>No hay ninguna ejecución en curso.</translation>
    </message>
    <message>
        <source>The platform is holding, but the pain event could not be stored: %1</source>
        <translation>La plataforma se detiene, pero el evento de dolor no se pudo guardar: %1</translation>
    </message>
    <message>
        <source>Pain at %1 (measured %2): the platform is slowing to a hold. Ask the patient&apos;s rating and record it.</source>
        <translation>Dolor en %1 (medido: %2): la plataforma frena hasta detenerse. Pregunte al paciente su valoración y regístrela.</translation>
    </message>
    <message>
        <source>Pain at %1: the platform is slowing to a hold. Ask the patient&apos;s rating and record it.</source>
        <translation>Dolor en %1: la plataforma frena hasta detenerse. Pregunte al paciente su valoración y regístrela.</translation>
    </message>
    <message>
        <source>Pain %1/10 reaches the stop rule (%2): the session is stopping, back to neutral.</source>
        <translation>Dolor %1/10: alcanza la regla de parada (%2); la sesión se detiene y vuelve a neutro.</translation>
    </message>
    <message>
        <source>Pain %1/10 recorded. Resume when the patient is ready, or stop.</source>
        <translation>Dolor %1/10 registrado. Reanude cuando el paciente esté listo, o detenga.</translation>
    </message>
    <message>
        <source>The rating was not recorded: %1</source>
        <translation>La valoración no se registró: %1</translation>
    </message>
    <message>
        <source>Pain after run %1: %2/10, recorded.</source>
        <translation>Dolor después de la ejecución %1: %2/10, registrado.</translation>
    </message>
    <message>
        <source>The pain after the run was not recorded: %1</source>
        <translation>El dolor después de la ejecución no se registró: %1</translation>
    </message>
</context>
<context>
    <name>talus::ui::PainRuleEditor</name>
    <message>
        <source>Stop the session when pain reaches</source>
        <translation>Detener la sesión cuando el dolor llegue a</translation>
    </message>
    <message>
        <source>no rule</source>
        <translation>sin regla</translation>
    </message>
    <message>
        <source>/10</source>
        <translation>/10</translation>
    </message>
    <message>
        <source>Set stop r&amp;ule</source>
        <translation>Fijar regla de &amp;parada</translation>
    </message>
</context>
<context>
    <name>talus::ui::PatientForm</name>
    <message>
        <source>e.g. LIM-0042 (no real names here)</source>
        <translation>p. ej. LIM-0042 (sin nombres reales)</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>desconocido</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>no registrado</translation>
    </message>
    <message>
        <source>left</source>
        <translation>izquierdo</translation>
    </message>
    <message>
        <source>right</source>
        <translation>derecho</translation>
    </message>
    <message>
        <source>Code</source>
        <translation>Código</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Year of birth</source>
        <translation>Año de nacimiento</translation>
    </message>
    <message>
        <source>Sport</source>
        <translation>Deporte</translation>
    </message>
    <message>
        <source>Injured side</source>
        <translation>Lado lesionado</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notas</translation>
    </message>
    <message>
        <source>The code is required: a pseudonymous code that identifies the patient.</source>
        <translation>El código es obligatorio: un código seudónimo que identifica al paciente.</translation>
    </message>
    <message>
        <source>&amp;Save changes</source>
        <translation>&amp;Guardar cambios</translation>
    </message>
    <message>
        <source>&amp;Add patient</source>
        <translation>&amp;Añadir paciente</translation>
    </message>
    <message>
        <source>Ankle axis height</source>
        <translation>Altura del eje del tobillo</translation>
    </message>
    <message>
        <source>the device&apos;s</source>
        <translation>la del dispositivo</translation>
    </message>
    <message>
        <source> cm</source>
        <translation> cm</translation>
    </message>
    <message>
        <source>The ankle&apos;s axis (the tip of the outer ankle bone) above the foot plate. The platform turns below the foot, so the higher the ankle, the farther each pose pulls it off its axis; plans are checked for it.</source>
        <translation>El eje del tobillo (la punta del maléolo externo) sobre la placa del pie. La plataforma gira por debajo del pie: cuanto más alto está el tobillo, más lo aparta cada postura de su eje; los planes se comprueban para ello.</translation>
    </message>
</context>
<context>
    <name>talus::ui::PatientTableModel</name>
    <message>
        <source>Code</source>
        <translation>Código</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Born</source>
        <translation>Nacimiento</translation>
    </message>
    <message>
        <source>Sport</source>
        <translation>Deporte</translation>
    </message>
    <message>
        <source>Injured side</source>
        <translation>Lado lesionado</translation>
    </message>
    <message>
        <source>left</source>
        <translation>izquierdo</translation>
    </message>
    <message>
        <source>right</source>
        <translation>derecho</translation>
    </message>
</context>
<context>
    <name>talus::ui::PatientsScreen</name>
    <message>
        <source>Search by code, name or sport</source>
        <translation>Buscar por código, nombre o deporte</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>Nuevo paciente</translation>
    </message>
    <message>
        <source>Double-click a run to replay it</source>
        <translation>Haga doble clic en una ejecución para repetirla</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <source>Range-of-motion assessment</source>
        <translation>Evaluación del rango de movimiento</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Ejecuciones</translation>
    </message>
    <message>
        <source>No database is open: choose one in Settings.</source>
        <translation>No hay ninguna base de datos abierta: elija una en Configuración.</translation>
    </message>
    <message>
        <source>The patients cannot be read: %1</source>
        <translation>No se pueden leer los pacientes: %1</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>The assessments cannot be read: %1</source>
        <translation>No se pueden leer las evaluaciones: %1</translation>
    </message>
    <message>
        <source>The runs cannot be read: %1</source>
        <translation>No se pueden leer las ejecuciones: %1</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>Guardado %1.</translation>
    </message>
    <message>
        <source>Added %1.</source>
        <translation>Añadido %1.</translation>
    </message>
    <message>
        <source>The assessment was not recorded: %1</source>
        <translation>La evaluación no se registró: %1</translation>
    </message>
    <message>
        <source>Assessment recorded: plans for %1 are now checked against it.</source>
        <translation>Evaluación registrada: los planes de %1 se comprueban ahora con ella.</translation>
    </message>
    <message>
        <source>Not recorded: measure every direction first (%1 not entered).</source>
        <translation>No se registró: mida primero todas las direcciones (falta: %1).</translation>
    </message>
    <message>
        <source>New patient: %1 stays the patient of the Run screen until the new one is added.</source>
        <translation>Paciente nuevo: %1 sigue siendo el paciente de la pantalla Ejecución hasta que se añada el nuevo.</translation>
    </message>
    <message>
        <source>&amp;New patient</source>
        <translation>&amp;Nuevo paciente</translation>
    </message>
    <message>
        <source>Cumberland Ankle Instability Tool (CAIT)</source>
        <translation>Cumberland Ankle Instability Tool (CAIT), traducción de trabajo</translation>
    </message>
    <message>
        <source>Pain and outcomes</source>
        <translation>Dolor y resultados</translation>
    </message>
    <message>
        <source>Pain and outcomes cannot be read: %1</source>
        <translation>No se pueden leer el dolor y los resultados: %1</translation>
    </message>
    <message>
        <source>CAIT recorded for the left ankle: %1/30.</source>
        <translation>CAIT registrado para el tobillo izquierdo: %1/30.</translation>
    </message>
    <message>
        <source>CAIT recorded for the right ankle: %1/30.</source>
        <translation>CAIT registrado para el tobillo derecho: %1/30.</translation>
    </message>
    <message>
        <source>The CAIT was not recorded: %1</source>
        <translation>El CAIT no se registró: %1</translation>
    </message>
    <message>
        <source>The pain stop rule was not set: %1</source>
        <translation>La regla de parada por dolor no se fijó: %1</translation>
    </message>
    <message>
        <source>Pain stop rule set: a session stops when pain reaches %1/10.</source>
        <translation>Regla de parada fijada: la sesión se detiene cuando el dolor llega a %1/10.</translation>
    </message>
    <message>
        <source>No pain stop rule: sessions are not stopped by a pain rating.</source>
        <translation>Sin regla de parada por dolor: ninguna valoración de dolor detiene las sesiones.</translation>
    </message>
</context>
<context>
    <name>talus::ui::PlanChecker</name>
    <message>
        <source>The plan has no exercises yet.</source>
        <translation>El plan aún no tiene ejercicios.</translation>
    </message>
</context>
<context>
    <name>talus::ui::PlatformView</name>
    <message>
        <source>&lt;b&gt;3D view unavailable&lt;/b&gt;&lt;br&gt;No X display answers here (DISPLAY is unset or its server is not running), and the 3D renderer needs one.&lt;br&gt;Every pose is still checked below; run the console on a desktop or under Xvfb to see the platform.</source>
        <translation>&lt;b&gt;Vista 3D no disponible&lt;/b&gt;&lt;br&gt;Aquí no responde ninguna pantalla X (DISPLAY no está definida o su servidor no está en marcha) y el renderizador 3D la necesita.&lt;br&gt;Cada postura se sigue comprobando abajo; ejecute la consola en un escritorio o con Xvfb para ver la plataforma.</translation>
    </message>
    <message>
        <source>Camera:</source>
        <translation>Cámara:</translation>
    </message>
    <message>
        <source>Front</source>
        <translation>Frente</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Lado</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Arriba</translation>
    </message>
    <message>
        <source>Free orbit</source>
        <translation>Órbita libre</translation>
    </message>
    <message>
        <source>Show reachable envelope</source>
        <translation>Mostrar la envolvente alcanzable</translation>
    </message>
    <message>
        <source>Where the toes can go over every orientation the device can reach</source>
        <translation>Hasta dónde llegan los dedos del pie en cada orientación que alcanza el dispositivo</translation>
    </message>
    <message>
        <source>leg %1 at %2 % of its stroke</source>
        <translation>actuador %1 al %2 % de su carrera</translation>
    </message>
    <message>
        <source>Reachable: %1.</source>
        <translation>Alcanzable: %1.</translation>
    </message>
    <message>
        <source>No pose</source>
        <translation>Sin postura</translation>
    </message>
    <message>
        <source>Measured: %1</source>
        <translation>Medida: %1</translation>
    </message>
    <message>
        <source>Not reachable.</source>
        <translation>No alcanzable.</translation>
    </message>
    <message>
        <source>Reachable: up to %1 % of the stroke in use</source>
        <translation>Alcanzable: se usa hasta el %1 % de la carrera</translation>
    </message>
    <message>
        <source>%1 is beyond the patient&apos;s pain-free range (%2: %3).</source>
        <translation>%1 está fuera del rango sin dolor del paciente (%2: %3).</translation>
    </message>
    <message>
        <source>%1 is beyond the device&apos;s clinical range (%2: %3).</source>
        <translation>%1 está fuera del rango clínico del dispositivo (%2: %3).</translation>
    </message>
    <message>
        <source>Too close to a position where the platform loses control of a movement (a singular pose).</source>
        <translation>Demasiado cerca de una posición en la que la plataforma pierde el control de un movimiento (una postura singular).</translation>
    </message>
    <message>
        <source>Not allowed: the platform can reach it, but validation would refuse it.</source>
        <translation>No permitida: la plataforma puede alcanzarla, pero la validación la rechazaría.</translation>
    </message>
    <message>
        <source>Measured: not current, the device is not reporting (its last report: %1)</source>
        <translation>Medida: no actual, el dispositivo no está informando (su último informe: %1)</translation>
    </message>
    <message>
        <source>Measured: unknown, nothing reported since the platform last moved</source>
        <translation>Medida: desconocida, nada informado desde que la plataforma se movió por última vez</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>Pie izquierdo</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>Pie derecho</translation>
    </message>
    <message>
        <source>medial</source>
        <translation>medial</translation>
    </message>
    <message>
        <source>lateral</source>
        <translation>lateral</translation>
    </message>
    <message>
        <source>ankle axis %1 cm off</source>
        <translation>eje del tobillo desplazado %1 cm</translation>
    </message>
</context>
<context>
    <name>talus::ui::PlaybackBar</name>
    <message>
        <source>Play</source>
        <translation>Reproducir</translation>
    </message>
    <message>
        <source>Drag to move through the session</source>
        <translation>Arrastre para recorrer la sesión</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Playback speed</source>
        <translation>Velocidad de reproducción</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
</context>
<context>
    <name>talus::ui::PreSessionChecklistPanel</name>
    <message>
        <source>Before Start</source>
        <translation>Antes de iniciar</translation>
    </message>
    <message>
        <source>Foot strappe&amp;d</source>
        <translation>Pie s&amp;ujeto con las correas</translation>
    </message>
    <message>
        <source>Pain-free &amp;limits confirmed today</source>
        <translation>Lí&amp;mites sin dolor confirmados hoy</translation>
    </message>
    <message>
        <source>Pain &amp;before the run (0-10)</source>
        <translation>Dolor ant&amp;es de la ejecución (0-10)</translation>
    </message>
    <message>
        <source>not rated</source>
        <translation>sin valorar</translation>
    </message>
    <message>
        <source>The patient&apos;s pain now, 0 (none) to 10 (the worst imaginable)</source>
        <translation>El dolor del paciente ahora, de 0 (ninguno) a 10 (el peor imaginable)</translation>
    </message>
    <message>
        <source>Checklist complete.</source>
        <translation>Lista de comprobación completa.</translation>
    </message>
    <message>
        <source>Start is off: %1</source>
        <translation>Iniciar está desactivado: %1</translation>
    </message>
    <message>
        <source>Answered for the run in progress; the next run asks again.</source>
        <translation>Respondida para la ejecución en curso; la siguiente ejecución vuelve a preguntarla.</translation>
    </message>
</context>
<context>
    <name>talus::ui::RangeProgressChart</name>
    <message>
        <source>date</source>
        <translation>fecha</translation>
    </message>
    <message>
        <source>%1 over time</source>
        <translation>%1 a lo largo del tiempo</translation>
    </message>
    <message>
        <source>pain-free %1</source>
        <translation>%1 sin dolor</translation>
    </message>
    <message>
        <source>reached %1</source>
        <translation>%1 alcanzada</translation>
    </message>
    <message>
        <source>degrees (+ %1)</source>
        <translation>grados (+ %1)</translation>
    </message>
    <message>
        <source>measured on the device</source>
        <translation>medido en el dispositivo</translation>
    </message>
</context>
<context>
    <name>talus::ui::ReplayScreen</name>
    <message>
        <source>No run chosen</source>
        <translation>Ninguna ejecución elegida</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Ejecuciones</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>Eventos</translation>
    </message>
    <message>
        <source>Export run</source>
        <translation>Exportar ejecución</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Exported to %1.</source>
        <translation>Exportado a %1.</translation>
    </message>
    <message>
        <source>Session report</source>
        <translation>Informe de la sesión</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Report written to %1.</source>
        <translation>Informe escrito en %1.</translation>
    </message>
    <message>
        <source>The runs cannot be read: %1</source>
        <translation>No se pueden leer las ejecuciones: %1</translation>
    </message>
    <message>
        <source>The patient&apos;s progress cannot be read: %1</source>
        <translation>No se puede leer el progreso del paciente: %1</translation>
    </message>
    <message>
        <source>No database is open.</source>
        <translation>No hay ninguna base de datos abierta.</translation>
    </message>
    <message>
        <source>Run %1 cannot be replayed: %2</source>
        <translation>La ejecución %1 no se puede repetir: %2</translation>
    </message>
    <message>
        <source>Run %1: %2, %3, %4</source>
        <translation>Ejecución %1: %2, %3, %4</translation>
    </message>
    <message>
        <source>%1 samples, %2 measured, %3 long.</source>
        <translation>%1 muestras, %2 medidas, dura %3.</translation>
    </message>
    <message>
        <source>Choose a run first.</source>
        <translation>Elija primero una ejecución.</translation>
    </message>
    <message>
        <source>The run was not exported: %1</source>
        <translation>La ejecución no se exportó: %1</translation>
    </message>
    <message>
        <source>&amp;Export run to CSV…</source>
        <translation>&amp;Exportar la ejecución a CSV…</translation>
    </message>
    <message>
        <source>Session &amp;report (PDF)…</source>
        <translation>&amp;Informe de la sesión (PDF)…</translation>
    </message>
    <message>
        <source>Device &amp;details</source>
        <translation>&amp;Detalles del dispositivo</translation>
    </message>
    <message>
        <source>Also list what the device layer noted for engineers: the connection, timing, the device&apos;s clock and states.</source>
        <translation>Listar también lo que la capa del dispositivo anotó para los ingenieros: la conexión, la temporización, el reloj del dispositivo y sus estados.</translation>
    </message>
    <message>
        <source>%1, run by %2</source>
        <translation>%1, realizada por %2</translation>
    </message>
    <message>
        <source>Range over time</source>
        <translation>Rango en el tiempo</translation>
    </message>
    <message>
        <source>Pain and CAIT</source>
        <translation>Dolor y CAIT</translation>
    </message>
    <message>
        <source>This session</source>
        <translation>Esta sesión</translation>
    </message>
    <message>
        <source>Choose a run to see what it planned, reached and hurt.</source>
        <translation>Elija una ejecución para ver lo que planificó, lo que alcanzó y el dolor que hubo.</translation>
    </message>
    <message>
        <source>The run&apos;s patient&apos;s records cannot be read: %1</source>
        <translation>No se pueden leer los registros del paciente de la ejecución: %1</translation>
    </message>
</context>
<context>
    <name>talus::ui::RequirementsTableModel</name>
    <message>
        <source>Requirement</source>
        <translation>Requisito</translation>
    </message>
    <message>
        <source>Measured</source>
        <translation>Medido</translation>
    </message>
    <message>
        <source>Bound</source>
        <translation>Límite</translation>
    </message>
    <message>
        <source>Met</source>
        <translation>Cumple</translation>
    </message>
    <message>
        <source>How it was computed</source>
        <translation>Cómo se calculó</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>desconocido</translation>
    </message>
    <message numerus="yes">
        <source>%n out of reach</source>
        <comment>poses of the range</comment>
        <translation>
            <numerusform>%n fuera de alcance</numerusform>
            <numerusform>%n fuera de alcance</numerusform>
        </translation>
    </message>
    <message>
        <source>Reach %1</source>
        <translation>Alcanzar %1</translation>
    </message>
    <message>
        <source>Reach the end of %1</source>
        <translation>Alcanzar el final de %1</translation>
    </message>
    <message>
        <source>Reach every combination of the clinical range</source>
        <translation>Alcanzar todas las combinaciones del rango clínico</translation>
    </message>
    <message>
        <source>Weigh at most %1</source>
        <translation>Pesar como máximo %1</translation>
    </message>
    <message>
        <source>Carry the foot&apos;s load anywhere on the plate, at every pose</source>
        <translation>Soportar la carga del pie en cualquier punto de la placa, en cada postura</translation>
    </message>
    <message>
        <source>Move the ankle into %1 against its resistance</source>
        <translation>Llevar el tobillo a %1 venciendo su resistencia</translation>
    </message>
    <message>
        <source>Keep the ankle near its own axis (not the paper&apos;s)</source>
        <translation>Mantener el tobillo cerca de su propio eje (no es del artículo)</translation>
    </message>
    <message>
        <source>That movement alone, from neutral in %1° steps, for either foot</source>
        <translation>Ese movimiento solo, desde neutro en pasos de %1°, para cualquiera de los pies</translation>
    </message>
    <message>
        <source>Every combination on a %1° grid, for either foot</source>
        <translation>Cada combinación en una rejilla de %1°, para cualquiera de los pies</translation>
    </message>
    <message>
        <source>The sum of the profile&apos;s component masses</source>
        <translation>La suma de las masas de los componentes del perfil</translation>
    </message>
    <message>
        <source>Unknown: the profile gives no component masses, and a mass is never estimated</source>
        <translation>Desconocido: el perfil no da las masas de los componentes, y una masa nunca se estima</translation>
    </message>
    <message>
        <source>Statics at every pose on a %1° grid, the load straight down at each corner of the plate</source>
        <translation>Estática en cada postura de una rejilla de %1°, con la carga en vertical en cada esquina de la placa</translation>
    </message>
    <message>
        <source>Statics from neutral to the end of the range every %1°, the ankle resisting with the paper&apos;s 20 N or its passive stiffness, whichever is larger</source>
        <translation>Estática desde neutro hasta el final del rango cada %1°, con el tobillo resistiendo con los 20 N del artículo o con su rigidez pasiva, lo que sea mayor</translation>
    </message>
    <message>
        <source>Where the platform carries the ankle&apos;s axis at every pose on a %1° grid</source>
        <translation>Adónde lleva la plataforma el eje del tobillo en cada postura de una rejilla de %1°</translation>
    </message>
    <message>
        <source>none given</source>
        <translation>no indicado</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>sí</translation>
    </message>
    <message>
        <source>no</source>
        <translation>no</translation>
    </message>
</context>
<context>
    <name>talus::ui::RomAssessmentEditor</name>
    <message>
        <source>Dorsiflexion</source>
        <translation>Dorsiflexión</translation>
    </message>
    <message>
        <source>Plantarflexion</source>
        <translation>Flexión plantar</translation>
    </message>
    <message>
        <source>Eversion</source>
        <translation>Eversión</translation>
    </message>
    <message>
        <source>Inversion</source>
        <translation>Inversión</translation>
    </message>
    <message>
        <source>Abduction</source>
        <translation>Abducción</translation>
    </message>
    <message>
        <source>Adduction</source>
        <translation>Aducción</translation>
    </message>
    <message>
        <source>How it was measured, pain reported, ...</source>
        <translation>Cómo se midió, dolor referido, ...</translation>
    </message>
    <message>
        <source>Assessed</source>
        <translation>Evaluado</translation>
    </message>
    <message>
        <source>Dorsi / plantar</source>
        <translation>Dorsi / plantar</translation>
    </message>
    <message>
        <source>Ever / inver</source>
        <translation>Ever / inver</translation>
    </message>
    <message>
        <source>Abd / add</source>
        <translation>Abd / adu</translation>
    </message>
    <message>
        <source>Pain-free range, in degrees from neutral:</source>
        <translation>Rango sin dolor, en grados desde la posición neutra:</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Nota</translation>
    </message>
    <message>
        <source>&amp;Record assessment</source>
        <translation>&amp;Registrar evaluación</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Origen</translation>
    </message>
    <message>
        <source>Goniometer</source>
        <translation>Goniómetro</translation>
    </message>
    <message>
        <source>Device, jogged at %1°/s</source>
        <translation>Dispositivo, movido a mano a %1°/s</translation>
    </message>
</context>
<context>
    <name>talus::ui::RunScreen</name>
    <message>
        <source>Ready</source>
        <translation>Listo</translation>
    </message>
    <message>
        <source>Connecting to the device…</source>
        <translation>Conectando con el dispositivo…</translation>
    </message>
    <message>
        <source>Homing…</source>
        <translation>Buscando el origen…</translation>
    </message>
    <message>
        <source>Moving to the first pose…</source>
        <translation>Yendo a la primera postura…</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>En ejecución</translation>
    </message>
    <message>
        <source>Pausing…</source>
        <translation>Pausando…</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>En pausa</translation>
    </message>
    <message>
        <source>Resuming…</source>
        <translation>Reanudando…</translation>
    </message>
    <message>
        <source>Stopping: returning to neutral…</source>
        <translation>Deteniendo: volviendo a la posición neutra…</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>Terminado</translation>
    </message>
    <message>
        <source>Homed (%1). Ready to start.</source>
        <translation>En el origen (%1). Listo para empezar.</translation>
    </message>
    <message>
        <source>Homing failed: %1.</source>
        <translation>La búsqueda del origen falló: %1.</translation>
    </message>
    <message>
        <source>Nothing was recorded; no run was started.</source>
        <translation>No se registró nada; no se inició ninguna ejecución.</translation>
    </message>
    <message>
        <source>Not homed</source>
        <translation>Sin origen</translation>
    </message>
    <message>
        <source>sim: the simulated platform; serial:PATH: a controller on a serial port</source>
        <translation>sim: la plataforma simulada; serial:RUTA: un controlador en un puerto serie</translation>
    </message>
    <message>
        <source>EMERGENCY STOP
(Space or Esc)</source>
        <translation>PARADA DE EMERGENCIA
(Espacio o Esc)</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Dispositivo</translation>
    </message>
    <message>
        <source>The simulated platform</source>
        <translation>La plataforma simulada</translation>
    </message>
    <message>
        <source>Patient: %1 %2</source>
        <translation>Paciente: %1 %2</translation>
    </message>
    <message>
        <source>Patient: none chosen (choose one on the Patients screen)</source>
        <translation>Paciente: ninguno elegido (elija uno en la pantalla Pacientes)</translation>
    </message>
    <message>
        <source>Plan: %1, %2 exercises, %3</source>
        <translation>Plan: %1, %2 ejercicios, %3</translation>
    </message>
    <message>
        <source>Plan: none (compose one and press &quot;Use this plan for the run&quot;)</source>
        <translation>Plan: ninguno (componga uno y pulse «Usar este plan para la ejecución»)</translation>
    </message>
    <message>
        <source>Choose a patient and a plan first.</source>
        <translation>Elija primero un paciente y un plan.</translation>
    </message>
    <message>
        <source>Nothing moved and nothing was recorded.</source>
        <translation>Nada se movió y nada se registró.</translation>
    </message>
    <message>
        <source>Time left: 0:00</source>
        <translation>Tiempo restante: 0:00</translation>
    </message>
    <message>
        <source>Completed</source>
        <translation>Completada</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Detenida</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>PARADA DE EMERGENCIA</translation>
    </message>
    <message>
        <source>DEVICE FAULT</source>
        <translation>FALLA DEL DISPOSITIVO</translation>
    </message>
    <message>
        <source>Exercise %1 of %2: %3</source>
        <translation>Ejercicio %1 de %2: %3</translation>
    </message>
    <message>
        <source>Repetition %1 of %2</source>
        <translation>Repetición %1 de %2</translation>
    </message>
    <message>
        <source>Between repetitions</source>
        <translation>Entre repeticiones</translation>
    </message>
    <message>
        <source>Time left: %1</source>
        <translation>Tiempo restante: %1</translation>
    </message>
    <message>
        <source>Home and Start are off; plans can still be composed.</source>
        <translation>Origen e Iniciar están desactivados; los planes se pueden seguir componiendo.</translation>
    </message>
    <message>
        <source>Blocked</source>
        <translation>Bloqueado</translation>
    </message>
    <message>
        <source>No database is open: the run could not be logged, so it does not start.</source>
        <translation>No hay ninguna base de datos abierta: la ejecución no se podría registrar, así que no empieza.</translation>
    </message>
    <message>
        <source>Acknowledged: Home or Start when the patient is ready.</source>
        <translation>Confirmado: Origen o Iniciar cuando el paciente esté listo.</translation>
    </message>
    <message>
        <source>actuator %1 home</source>
        <translation>actuador %1 en el origen</translation>
    </message>
    <message>
        <source>actuator %1 %2 % (%3 mm to go)</source>
        <translation>actuador %1 %2 % (faltan %3 mm)</translation>
    </message>
    <message>
        <source>Homing: %1</source>
        <translation>Buscando el origen: %1</translation>
    </message>
    <message>
        <source>out of the platform&apos;s reach</source>
        <translation>fuera del alcance de la plataforma</translation>
    </message>
    <message>
        <source>too close to a position where the platform loses control of a movement</source>
        <translation>demasiado cerca de una posición en la que la plataforma pierde el control de un movimiento</translation>
    </message>
    <message>
        <source>outside the clinical range</source>
        <translation>fuera del rango clínico</translation>
    </message>
    <message>
        <source>No plan can run with the device profile %1: every plan starts and ends at neutral, and neutral is %2.</source>
        <translation>Ningún plan puede ejecutarse con el perfil de dispositivo %1: todo plan empieza y termina en la posición neutra, y la posición neutra está %2.</translation>
    </message>
    <message>
        <source>Choose another device profile in Settings; plans can still be composed.</source>
        <translation>Elija otro perfil de dispositivo en Configuración; los planes se pueden seguir componiendo.</translation>
    </message>
    <message>
        <source>Device profile %1 in use: Start homes the device with it first.</source>
        <translation>Perfil de dispositivo %1 en uso: Iniciar busca primero el origen del dispositivo con él.</translation>
    </message>
    <message>
        <source>%1 The first: %2</source>
        <translation>%1 La primera: %2</translation>
    </message>
    <message>
        <source>&amp;Find ports</source>
        <translation>&amp;Buscar puertos</translation>
    </message>
    <message>
        <source>&amp;Home</source>
        <translation>&amp;Origen</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;Iniciar</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pausa</translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation>&amp;Reanudar</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>&amp;Detener</translation>
    </message>
    <message>
        <source>F&amp;oot on the platform</source>
        <translation>Pie en la pla&amp;taforma</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Elegir…</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>Pie izquierdo</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>Pie derecho</translation>
    </message>
    <message>
        <source>Say which foot is strapped to the platform: the plan is mirrored for it.</source>
        <translation>Indique qué pie está sujeto a la plataforma: el plan se refleja para ese pie.</translation>
    </message>
    <message>
        <source>Not the injured side recorded for this patient; the run&apos;s events will say so.</source>
        <translation>No es el lado lesionado registrado para este paciente; los eventos de la sesión lo indicarán.</translation>
    </message>
    <message>
        <source>The plan is mirrored for this foot and checked again before anything moves.</source>
        <translation>El plan se refleja para este pie y se vuelve a comprobar antes de que nada se mueva.</translation>
    </message>
    <message>
        <source>Confirm which foot is on the platform first.</source>
        <translation>Confirme primero qué pie está en la plataforma.</translation>
    </message>
    <message>
        <source>Not started</source>
        <translation>No iniciada</translation>
    </message>
    <message>
        <source>The run ended before the plan&apos;s end; the bar shows how far it got.</source>
        <translation>La sesión terminó antes del final del plan; la barra muestra hasta dónde llegó.</translation>
    </message>
    <message>
        <source>Not connected: Home or Start connects to the device first.</source>
        <translation>Sin conexión: Origen o Iniciar conectan primero con el dispositivo.</translation>
    </message>
    <message>
        <source>The composer&apos;s &quot;%1&quot; has changes this run does not include. To run them, press &quot;Use this plan for the run&quot; in the composer (%2).</source>
        <translation>«%1» tiene en el editor cambios que esta ejecución no incluye. Para ejecutarlos, pulse «Usar este plan para la ejecución» en el editor (%2).</translation>
    </message>
    <message>
        <source>Jogging: hold a direction to move</source>
        <translation>Movimiento manual: mantenga pulsado un sentido para mover</translation>
    </message>
    <message>
        <source>Choose a patient first.</source>
        <translation>Elija primero un paciente.</translation>
    </message>
    <message>
        <source>Jog at %1°/s: hold a direction to move the foot, let go to hold.</source>
        <translation>Movimiento manual a %1°/s: mantenga pulsado un sentido para mover el pie, suéltelo para detenerlo.</translation>
    </message>
    <message>
        <source>Moving</source>
        <translation>En movimiento</translation>
    </message>
    <message>
        <source>Holding</source>
        <translation>Detenido</translation>
    </message>
    <message>
        <source>The database does not take this run&apos;s log now: %1 rows wait. The run stops safely.</source>
        <translation>La base de datos no acepta ahora el registro de esta ejecución: esperan %1 filas. La ejecución se detiene de forma segura.</translation>
    </message>
    <message>
        <source>The run&apos;s log is behind: %1 rows wait for the database.</source>
        <translation>El registro de la ejecución va con retraso: %1 filas esperan a la base de datos.</translation>
    </message>
    <message>
        <source>Nothing is lost: the rows wait in memory, copied to a recovery file on this computer as they wait, and arrive if the database takes them again; what it still refuses when the run is closed stays in that file, which Settings offers to import.</source>
        <translation>No se pierde nada: las filas esperan en memoria, copiadas a un archivo de recuperación en este ordenador mientras esperan, y llegan si la base de datos vuelve a aceptarlas; lo que aún rechace al cerrar la ejecución queda en ese archivo, que Configuración ofrece importar.</translation>
    </message>
    <message>
        <source>The device did not confirm that it stopped: use the platform&apos;s hardware emergency stop.</source>
        <translation>El dispositivo no confirmó que se detuvo: use la parada de emergencia física de la plataforma.</translation>
    </message>
    <message>
        <source>Device halted: a device fault, not yet acknowledged.</source>
        <translation>Dispositivo detenido: una falla del dispositivo, aún sin confirmar.</translation>
    </message>
    <message>
        <source>Device halted: an emergency stop, not yet acknowledged.</source>
        <translation>Dispositivo detenido: una parada de emergencia, aún sin confirmar.</translation>
    </message>
</context>
<context>
    <name>talus::ui::RunSummaryModel</name>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>Sentido</translation>
    </message>
    <message>
        <source>Planned</source>
        <translation>Planificado</translation>
    </message>
    <message>
        <source>Reached</source>
        <translation>Alcanzado</translation>
    </message>
    <message>
        <source>Pain-free limit at the time</source>
        <translation>Límite sin dolor entonces</translation>
    </message>
    <message>
        <source>not planned</source>
        <translation>no planificado</translation>
    </message>
    <message>
        <source>not reached</source>
        <translation>no alcanzado</translation>
    </message>
    <message>
        <source>%1 (measured)</source>
        <translation>%1 (medida)</translation>
    </message>
    <message>
        <source>%1 (commanded)</source>
        <translation>%1 (ordenada)</translation>
    </message>
    <message>
        <source>not assessed</source>
        <translation>sin valorar</translation>
    </message>
</context>
<context>
    <name>talus::ui::RunTableModel</name>
    <message>
        <source>Started</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Muestras</translation>
    </message>
    <message>
        <source>Run by</source>
        <translation>Realizada por</translation>
    </message>
</context>
<context>
    <name>talus::ui::SessionTimeline</name>
    <message>
        <source>Session timeline</source>
        <translation>Línea de tiempo de la sesión</translation>
    </message>
    <message>
        <source>No exercises yet</source>
        <translation>Aún no hay ejercicios</translation>
    </message>
    <message>
        <source>every pose valid</source>
        <translation>todas las posturas válidas</translation>
    </message>
    <message numerus="yes">
        <source>%n invalid stretch(es)</source>
        <translation>
            <numerusform>%n tramo no válido</numerusform>
            <numerusform>%n tramos no válidos</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>talus::ui::SettingsScreen</name>
    <message>
        <source>Where the database is</source>
        <translation>Dónde está la base de datos</translation>
    </message>
    <message>
        <source>SQLite databases (*.sqlite *.db)</source>
        <translation>Bases de datos SQLite (*.sqlite *.db)</translation>
    </message>
    <message>
        <source>Built-in: default device</source>
        <translation>Integrado: dispositivo predeterminado</translation>
    </message>
    <message>
        <source>Built-in: the paper&apos;s geometry</source>
        <translation>Integrado: la geometría del artículo</translation>
    </message>
    <message>
        <source>From a file</source>
        <translation>Desde un archivo</translation>
    </message>
    <message>
        <source>Device profile file (.json)</source>
        <translation>Archivo de perfil de dispositivo (.json)</translation>
    </message>
    <message>
        <source>Device profile</source>
        <translation>Perfil de dispositivo</translation>
    </message>
    <message>
        <source>Device profiles (*.json)</source>
        <translation>Perfiles de dispositivo (*.json)</translation>
    </message>
    <message>
        <source>Choose where the database is.</source>
        <translation>Elija dónde está la base de datos.</translation>
    </message>
    <message>
        <source>The database path %1 is a folder, not a file.</source>
        <translation>La ruta de la base de datos %1 es una carpeta, no un archivo.</translation>
    </message>
    <message>
        <source>The database folder %1 is a file.</source>
        <translation>La carpeta de la base de datos %1 es un archivo.</translation>
    </message>
    <message>
        <source>The database folder %1 cannot be written to.</source>
        <translation>No se puede escribir en la carpeta de la base de datos %1.</translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation>No aplicado: %1</translation>
    </message>
    <message>
        <source>Not applied: the device profile cannot be used: %1</source>
        <translation>No aplicado: el perfil de dispositivo no se puede usar: %1</translation>
    </message>
    <message>
        <source>Applied. Device profile “%1”.</source>
        <translation>Aplicado. Perfil de dispositivo «%1».</translation>
    </message>
    <message>
        <source>The language was changed.</source>
        <translation>Se ha cambiado el idioma.</translation>
    </message>
    <message>
        <source>&amp;Apply</source>
        <translation>&amp;Aplicar</translation>
    </message>
    <message>
        <source>&amp;Database</source>
        <translation>&amp;Base de datos</translation>
    </message>
    <message>
        <source>Device &amp;profile</source>
        <translation>&amp;Perfil del dispositivo</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <source>Loc&amp;k after idle</source>
        <translation>Bloquear tras inac&amp;tividad</translation>
    </message>
    <message>
        <source>&amp;Choose…</source>
        <translation>&amp;Elegir…</translation>
    </message>
    <message>
        <source>Ch&amp;oose…</source>
        <translation>E&amp;legir…</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nunca</translation>
    </message>
    <message>
        <source>With user accounts, the console locks after this long without use (0: never).</source>
        <translation>Con cuentas de usuario, la consola se bloquea tras este tiempo sin uso (0: nunca).</translation>
    </message>
    <message>
        <source>An SQLite file on this computer, or a clinic&apos;s PostgreSQL server: postgresql://user@host/clinic</source>
        <translation>Un archivo SQLite en este ordenador, o el servidor PostgreSQL de la clínica: postgresql://usuario@servidor/clinica</translation>
    </message>
    <message>
        <source>The database address %1 cannot be used: %2</source>
        <translation>La dirección de la base de datos %1 no se puede usar: %2</translation>
    </message>
    <message>
        <source>The database address %1 holds a password, which would be saved in the console&apos;s settings: keep it in ~/.pgpass (or PGPASSWORD) instead.</source>
        <translation>La dirección de la base de datos %1 contiene una contraseña, que se guardaría en la configuración de la consola: guárdela en ~/.pgpass (o PGPASSWORD).</translation>
    </message>
</context>
<context>
    <name>talus::ui::SpeedControl</name>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Velocidad</translation>
    </message>
    <message>
        <source>Slower</source>
        <translation>Más lento</translation>
    </message>
    <message>
        <source>Faster</source>
        <translation>Más rápido</translation>
    </message>
    <message>
        <source>The plan&apos;s path at a fraction of its speed, from %1 % to %2 %: never faster than the plan was checked for.</source>
        <translation>El recorrido del plan a una fracción de su velocidad, del %1 % al %2 %: nunca más rápido de lo que se comprobó el plan.</translation>
    </message>
    <message>
        <source>%1 % slower</source>
        <translation>un %1 % más lento</translation>
    </message>
    <message>
        <source>%1 % faster</source>
        <translation>un %1 % más rápido</translation>
    </message>
</context>
<context>
    <name>talus::ui::UserTableModel</name>
    <message>
        <source>admin</source>
        <translation>administrador</translation>
    </message>
    <message>
        <source>therapist</source>
        <translation>terapeuta</translation>
    </message>
    <message>
        <source>User</source>
        <translation>Usuario</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Rol</translation>
    </message>
    <message>
        <source>Since</source>
        <translation>Desde</translation>
    </message>
    <message>
        <source>Failed logins</source>
        <translation>Inicios fallidos</translation>
    </message>
    <message>
        <source>may log in</source>
        <translation>puede iniciar sesión</translation>
    </message>
    <message>
        <source>disabled since %1</source>
        <translation>desactivada desde el %1</translation>
    </message>
    <message>
        <source>Access</source>
        <translation>Acceso</translation>
    </message>
</context>
<context>
    <name>talus::ui::ViewScreen</name>
    <message>
        <source>No plan loaded: set the pose by hand, or open a plan to play it back.</source>
        <translation>Ningún plan cargado: ajuste la postura a mano o abra un plan para reproducirlo.</translation>
    </message>
    <message>
        <source>Open a session plan</source>
        <translation>Abrir un plan de sesión</translation>
    </message>
    <message>
        <source>Session plans (*.json);;All files (*)</source>
        <translation>Planes de sesión (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Postura</translation>
    </message>
    <message>
        <source>Positive: %1. Negative: %2.</source>
        <translation>Positivo: %1. Negativo: %2.</translation>
    </message>
    <message>
        <source>Positive values: dorsiflexion, eversion, abduction.</source>
        <translation>Valores positivos: dorsiflexión, eversión, abducción.</translation>
    </message>
    <message>
        <source>%1 · %2 long</source>
        <translation>%1 · dura %2</translation>
    </message>
    <message>
        <source>Could not open %1: %2</source>
        <translation>No se pudo abrir %1: %2</translation>
    </message>
    <message>
        <source>&amp;Open plan…</source>
        <translation>&amp;Abrir plan…</translation>
    </message>
    <message>
        <source>&amp;Neutral</source>
        <translation>&amp;Neutra</translation>
    </message>
</context>
<context>
    <name>talus::ui::ViolinChart</name>
    <message>
        <source>Reachable orientations per movement</source>
        <translation>Orientaciones alcanzables por movimiento</translation>
    </message>
    <message>
        <source>Angle (degrees)</source>
        <translation>Ángulo (grados)</translation>
    </message>
    <message>
        <source>Reachable workspace</source>
        <translation>Espacio de trabajo alcanzable</translation>
    </message>
    <message>
        <source>Clinical range</source>
        <translation>Rango clínico</translation>
    </message>
    <message>
        <source>Quartiles</source>
        <translation>Cuartiles</translation>
    </message>
    <message>
        <source>Median</source>
        <translation>Mediana</translation>
    </message>
</context>
<context>
    <name>talus::ui::WaitingRunLogModel</name>
    <message>
        <source>Cannot be read: %1</source>
        <translation>No se puede leer: %1</translation>
    </message>
    <message>
        <source>Its run is playing now: import it once the run has ended</source>
        <translation>Su ejecución está en curso: impórtelo cuando haya terminado</translation>
    </message>
    <message>
        <source>Run %1 is not in this database</source>
        <translation>La ejecución %1 no está en esta base de datos</translation>
    </message>
    <message>
        <source>Ready to import</source>
        <translation>Listo para importar</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Ejecución</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <source>Saved</source>
        <translation>Guardado</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Tamaño</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Estado</translation>
    </message>
</context>
<context>
    <name>talus::ui::WaitingRunLogsPanel</name>
    <message>
        <source>Run logs waiting outside the database</source>
        <translation>Registros de ejecución fuera de la base de datos</translation>
    </message>
    <message>
        <source>&amp;Import into their runs</source>
        <translation>Importar a sus e&amp;jecuciones</translation>
    </message>
    <message>
        <source>The selected logs, or all of them when none is selected.</source>
        <translation>Los registros seleccionados, o todos si no hay ninguno seleccionado.</translation>
    </message>
    <message>
        <source>Look a&amp;gain</source>
        <translation>Buscar otra ve&amp;z</translation>
    </message>
    <message>
        <source>No run log waits: every run&apos;s rows are in the database.</source>
        <translation>No espera ningún registro: las filas de todas las ejecuciones están en la base de datos.</translation>
    </message>
    <message numerus="yes">
        <source>%n run log(s) could not be written to the database during their runs and were saved on this computer instead. Import them to make them part of their runs (replay, reports, progress).</source>
        <translation>
            <numerusform>%n registro de ejecución no se pudo escribir en la base de datos durante su ejecución y se guardó en este ordenador. Impórtelo para que forme parte de su ejecución (reproducción, informes, progreso).</numerusform>
            <numerusform>%n registros de ejecución no se pudieron escribir en la base de datos durante sus ejecuciones y se guardaron en este ordenador. Impórtelos para que formen parte de sus ejecuciones (reproducción, informes, progreso).</numerusform>
        </translation>
    </message>
    <message>
        <source>Not imported: %1</source>
        <translation>No importado: %1</translation>
    </message>
    <message>
        <source>Run %1: %2 samples, %3 measurements and %4 events added.</source>
        <translation>Ejecución %1: se añadieron %2 muestras, %3 medidas y %4 eventos.</translation>
    </message>
    <message>
        <source>Not imported now: %1.</source>
        <translation>No se importa ahora: %1.</translation>
    </message>
    <message>
        <source>(%1 samples, %2 measurements and %3 events of its file were in the database already.)</source>
        <translation>(%1 muestras, %2 medidas y %3 eventos de su archivo ya estaban en la base de datos.)</translation>
    </message>
</context>
<context>
    <name>talus::ui::WorkspaceScreen</name>
    <message>
        <source>none found within ±90°</source>
        <translation>ninguna dentro de ±90°</translation>
    </message>
    <message>
        <source>inside the clinical range</source>
        <translation>dentro del rango clínico</translation>
    </message>
    <message>
        <source>%1° beyond the clinical range</source>
        <translation>a %1° del rango clínico</translation>
    </message>
    <message>
        <source>&lt;b&gt;The device reaches the whole clinical range&lt;/b&gt; (%1 combined poses checked at %2° steps); the tightest leg keeps %3 mm of stroke, at %4.</source>
        <translation>&lt;b&gt;El dispositivo alcanza todo el rango clínico&lt;/b&gt; (%1 posturas combinadas comprobadas en pasos de %2°); al actuador más justo le quedan %3 mm de carrera, en %4.</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#b3261e&apos;&gt;The device does not reach the whole clinical range&lt;/b&gt;: %1 of %2 combined poses are out of reach.</source>
        <translation>&lt;b style=&apos;color:#b3261e&apos;&gt;El dispositivo no alcanza todo el rango clínico&lt;/b&gt;: %1 de %2 posturas combinadas quedan fuera de su alcance.</translation>
    </message>
    <message>
        <source>For example %1: %2</source>
        <translation>Por ejemplo %1: %2</translation>
    </message>
    <message>
        <source>&lt;b&gt;Singularity margin.&lt;/b&gt; Worst conditioning inside the clinical range: %1 (at %2). Nearest ill-conditioned pose (condition above %3): %4. Nearest singular pose: %5.</source>
        <translation>&lt;b&gt;Margen de singularidad.&lt;/b&gt; Peor condicionamiento dentro del rango clínico: %1 (en %2). Postura mal condicionada más cercana (condición mayor que %3): %4. Postura singular más cercana: %5.</translation>
    </message>
    <message>
        <source>From neutral, 1° of abduction changes a leg by %1 mm%2.</source>
        <translation>Desde la posición neutra, 1° de abducción cambia un actuador en %1 mm%2.</translation>
    </message>
    <message>
        <source>: the device can hardly drive or sense abduction there</source>
        <translation>: allí el dispositivo apenas puede producir o detectar la abducción</translation>
    </message>
    <message>
        <source>%1: reachable %2, clinical %3%4</source>
        <translation>%1: alcanzable %2, clínico %3%4</translation>
    </message>
    <message>
        <source> (not all reachable)</source>
        <translation> (no todo alcanzable)</translation>
    </message>
    <message>
        <source>Quick (61 per axis)</source>
        <translation>Rápida (61 por eje)</translation>
    </message>
    <message>
        <source>As the paper (150 per axis)</source>
        <translation>Como el artículo (150 por eje)</translation>
    </message>
    <message>
        <source>Workspace of the device profile “%1”</source>
        <translation>Espacio de trabajo del perfil de dispositivo «%1»</translation>
    </message>
    <message>
        <source>Computing the workspace of “%1”…</source>
        <translation>Calculando el espacio de trabajo de «%1»…</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#b3261e&apos;&gt;The workspace could not be computed:&lt;/b&gt; %1</source>
        <translation>&lt;b style=&apos;color:#b3261e&apos;&gt;No se pudo calcular el espacio de trabajo:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <source>%1 of %2 orientations on a %3-per-axis grid over ±90° are reachable (%4 %).</source>
        <translation>%1 de %2 orientaciones de una rejilla de %3 por eje en ±90° son alcanzables (%4 %).</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>Pie derecho</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>Pie izquierdo</translation>
    </message>
    <message>
        <source>For a left foot: the movements and the clinical range are the left foot&apos;s.</source>
        <translation>Para un pie izquierdo: los movimientos y el rango clínico son los del pie izquierdo.</translation>
    </message>
    <message>
        <source>For a right foot: the movements and the clinical range are the right foot&apos;s.</source>
        <translation>Para un pie derecho: los movimientos y el rango clínico son los del pie derecho.</translation>
    </message>
    <message>
        <source>&amp;Resolution:</source>
        <translation>&amp;Resolución:</translation>
    </message>
    <message>
        <source>&amp;Foot:</source>
        <translation>&amp;Pie:</translation>
    </message>
    <message>
        <source>actuators&apos; rating</source>
        <translation>fuerza nominal de los actuadores</translation>
    </message>
    <message>
        <source>angle of the movement (°)</source>
        <translation>ángulo del movimiento (°)</translation>
    </message>
    <message>
        <source>force (N)</source>
        <translation>fuerza (N)</translation>
    </message>
    <message>
        <source>Hardest-working actuator, %1 N on the foot plate</source>
        <translation>Actuador más cargado, %1 N sobre la placa del pie</translation>
    </message>
    <message>
        <source>Hardest-working actuator under the foot&apos;s load</source>
        <translation>Actuador más cargado bajo la carga del pie</translation>
    </message>
    <message>
        <source>For each movement held at an angle, the largest force any actuator needs over the rest of the clinical range with the paper&apos;s support load straight down anywhere on the foot plate.</source>
        <translation>Para cada movimiento fijado en un ángulo, la mayor fuerza que necesita cualquier actuador en el resto del rango clínico, con la carga de apoyo del artículo en vertical en cualquier punto de la placa del pie.</translation>
    </message>
</context>
</TS>
