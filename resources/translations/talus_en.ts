<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>talus::clinic</name>
    <message>
        <source>the foot on the platform is confirmed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the foot is strapped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the pain-free limits were confirmed today</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the pain before the run is rated (0-10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pre-session checklist is not complete. Still to confirm: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pain before the run must be from 0 to 10, not %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pain before the run (%1/10) already reaches this patient&apos;s stop rule (%2): the session does not start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dorsiflexion</source>
        <translation type="unfinished">dorsiflexion</translation>
    </message>
    <message>
        <source>plantarflexion</source>
        <translation type="unfinished">plantarflexion</translation>
    </message>
    <message>
        <source>eversion</source>
        <translation type="unfinished">eversion</translation>
    </message>
    <message>
        <source>inversion</source>
        <translation type="unfinished">inversion</translation>
    </message>
    <message>
        <source>abduction</source>
        <translation type="unfinished">abduction</translation>
    </message>
    <message>
        <source>adduction</source>
        <translation type="unfinished">adduction</translation>
    </message>
    <message>
        <source>Held at the end of the clinical range: %1 %2°.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Held: further this way the platform comes too close to a position where it loses control of the motion.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Held: the platform&apos;s actuators or joints go no further this way.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::clinic::Clinic</name>
    <message>
        <source>The database %1 cannot be opened: %2</source>
        <translation>The database %1 cannot be opened: %2</translation>
    </message>
    <message>
        <source>The database cannot change now: %1.</source>
        <translation>The database cannot change now: %1.</translation>
    </message>
    <message>
        <source>The device profile cannot change now: %1.</source>
        <translation>The device profile cannot change now: %1.</translation>
    </message>
    <message>
        <source>The device profile %1 allows more than the shipped one, and no admin of this database has chosen it. Nothing moves until an admin applies a device profile in Settings.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::clinic::PlanDocument</name>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation>%1 cannot be read: %2</translation>
    </message>
    <message>
        <source>Start from template %1</source>
        <translation>Start from template %1</translation>
    </message>
    <message>
        <source>The template %1 cannot be used: %2</source>
        <translation>The template %1 cannot be used: %2</translation>
    </message>
    <message>
        <source>Open %1</source>
        <translation>Open %1</translation>
    </message>
    <message>
        <source>%1 cannot be opened: %2</source>
        <translation>%1 cannot be opened: %2</translation>
    </message>
    <message>
        <source>The plan cannot be saved yet: %1</source>
        <translation>The plan cannot be saved yet: %1</translation>
    </message>
    <message>
        <source>The plan was not saved: %1</source>
        <translation>The plan was not saved: %1</translation>
    </message>
    <message>
        <source>Plan %1 is not in the database.</source>
        <translation>Plan %1 is not in the database.</translation>
    </message>
    <message>
        <source>The stored plan cannot be opened: %1</source>
        <translation>The stored plan cannot be opened: %1</translation>
    </message>
    <message>
        <source>%1 cannot be written: %2</source>
        <translation>%1 cannot be written: %2</translation>
    </message>
</context>
<context>
    <name>talus::clinic::RunService</name>
    <message>
        <source>The device is busy: wait for it or press the emergency stop.</source>
        <translation>The device is busy: wait for it or press the emergency stop.</translation>
    </message>
    <message>
        <source>The plan cannot be played: %1</source>
        <translation>The plan cannot be played: %1</translation>
    </message>
    <message>
        <source>The device cannot be used: %1</source>
        <translation>The device cannot be used: %1</translation>
    </message>
    <message>
        <source>The run could not be opened in the database, so it does not start: %1</source>
        <translation>The run could not be opened in the database, so it does not start: %1</translation>
    </message>
    <message>
        <source>The device is busy.</source>
        <translation>The device is busy.</translation>
    </message>
    <message>
        <source>Homing did not start: %1</source>
        <translation>Homing did not start: %1</translation>
    </message>
    <message>
        <source>emergency stop pressed during homing</source>
        <translation>emergency stop pressed during homing</translation>
    </message>
    <message>
        <source>a run is in progress (it logs into this database and moves with this device profile); stop it or let it finish first</source>
        <translation>a run is in progress (it logs into this database and moves with this device profile); stop it or let it finish first</translation>
    </message>
    <message>
        <source>the device is homing with this device profile; wait for it to finish, or press the emergency stop, first</source>
        <translation>the device is homing with this device profile; wait for it to finish, or press the emergency stop, first</translation>
    </message>
    <message>
        <source>The run does not start: %1 Nothing moved.</source>
        <translation>The run does not start: %1 Nothing moved.</translation>
    </message>
    <message>
        <source>a device fault</source>
        <translation>a device fault</translation>
    </message>
    <message>
        <source>an emergency stop</source>
        <translation>an emergency stop</translation>
    </message>
    <message>
        <source>the platform was halted by %1 and nobody has acknowledged it yet. Check the patient, then press Acknowledge.</source>
        <translation>the platform was halted by %1 and nobody has acknowledged it yet. Check the patient, then press Acknowledge.</translation>
    </message>
    <message>
        <source>Homing does not start: %1</source>
        <translation>Homing does not start: %1</translation>
    </message>
    <message>
        <source>the device halted (%1)%2</source>
        <translation>the device halted (%1)%2</translation>
    </message>
    <message>
        <source>no actuator has moved for %1 s%2</source>
        <translation>no actuator has moved for %1 s%2</translation>
    </message>
    <message>
        <source>the device did not report itself homed within %1 s%2</source>
        <translation>the device did not report itself homed within %1 s%2</translation>
    </message>
    <message>
        <source>actuator %1 is %2 mm short of its home position</source>
        <translation>actuator %1 is %2 mm short of its home position</translation>
    </message>
    <message numerus="yes">
        <source>The plan is not valid for this patient and device (%n invalid stretch(es)). Fix it in the composer; nothing moved.</source>
        <translation>
            <numerusform>The plan is not valid for this patient and device (%n invalid stretch). Fix it in the composer; nothing moved.</numerusform>
            <numerusform>The plan is not valid for this patient and device (%n invalid stretches). Fix it in the composer; nothing moved.</numerusform>
        </translation>
    </message>
    <message>
        <source>The speed %1 % is not possible: it goes from %2 % to %3 % of the plan&apos;s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No run is playing: the speed is set for the next one when it starts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The jog speed %1°/s is not possible: it is above 0 and at most %2°/s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The jog could not be opened in the database, so it does not start: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Held: the platform&apos;s actuators or joints go no further this way.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A range is marked during a jog, where the patient says stop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No current measurement of the platform&apos;s pose: nothing was marked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing is marked: jog each direction and mark where the patient says stop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark both directions of an axis, or neither to keep its last assessment. Not marked: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The marks of one axis are the wrong way round (each direction&apos;s mark must lie on its own side): mark them again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The assessment was not recorded: %1</source>
        <translation type="unfinished">The assessment was not recorded: %1</translation>
    </message>
    <message>
        <source>the device did not confirm that it stopped: use the platform&apos;s hardware emergency stop, check the patient, then press Acknowledge.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1; then the device did not confirm that it stopped: use the platform&apos;s hardware emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The marks were made with %1 on the platform, not %2: jog again with this patient.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::console</name>
    <message>
        <source>The saved device profile %1 cannot be used (%2). Plans are checked against the built-in default device; Home and Start stay off until you choose a device profile in Settings.</source>
        <translation>The saved device profile %1 cannot be used (%2). Plans are checked against the built-in default device; Home and Start stay off until you choose a device profile in Settings.</translation>
    </message>
    <message>
        <source>The saved device profile could not be loaded: choose a device profile in Settings before the device moves.</source>
        <translation>The saved device profile could not be loaded: choose a device profile in Settings before the device moves.</translation>
    </message>
</context>
<context>
    <name>talus::ui</name>
    <message>
        <source>Abduction / adduction</source>
        <translation>Abduction / adduction</translation>
    </message>
    <message>
        <source>Dorsiflexion / plantarflexion</source>
        <translation>Dorsiflexion / plantarflexion</translation>
    </message>
    <message>
        <source>Eversion / inversion</source>
        <translation>Eversion / inversion</translation>
    </message>
    <message>
        <source>Circumduction</source>
        <translation>Circumduction</translation>
    </message>
    <message>
        <source>Poses placed by hand</source>
        <translation>Poses placed by hand</translation>
    </message>
    <message>
        <source>neutral</source>
        <translation>neutral</translation>
    </message>
    <message>
        <source>abduction</source>
        <translation>abduction</translation>
    </message>
    <message>
        <source>adduction</source>
        <translation>adduction</translation>
    </message>
    <message>
        <source>dorsiflexion</source>
        <translation>dorsiflexion</translation>
    </message>
    <message>
        <source>plantarflexion</source>
        <translation>plantarflexion</translation>
    </message>
    <message>
        <source>eversion</source>
        <translation>eversion</translation>
    </message>
    <message>
        <source>inversion</source>
        <translation>inversion</translation>
    </message>
    <message>
        <source>Minimum jerk (smoothest)</source>
        <translation>Minimum jerk (smoothest)</translation>
    </message>
    <message>
        <source>Cosine</source>
        <translation>Cosine</translation>
    </message>
    <message>
        <source>Trapezoid (constant acceleration)</source>
        <translation>Trapezoid (constant acceleration)</translation>
    </message>
    <message>
        <source>%1 × at %2/s</source>
        <translation>%1 × at %2/s</translation>
    </message>
    <message>
        <source>%1: dorsiflexion %2 to %3, eversion %4 to %5, %6</source>
        <translation>%1: dorsiflexion %2 to %3, eversion %4 to %5, %6</translation>
    </message>
    <message>
        <source>%1: %2 poses, %3 ×</source>
        <translation>%1: %2 poses, %3 ×</translation>
    </message>
    <message>
        <source>Pose not a number</source>
        <translation>Pose not a number</translation>
    </message>
    <message>
        <source>Leg too short (stroke minimum)</source>
        <translation>Leg too short (stroke minimum)</translation>
    </message>
    <message>
        <source>Leg too long (stroke maximum)</source>
        <translation>Leg too long (stroke maximum)</translation>
    </message>
    <message>
        <source>Base joint bent too far</source>
        <translation>Base joint bent too far</translation>
    </message>
    <message>
        <source>Platform joint bent too far</source>
        <translation>Platform joint bent too far</translation>
    </message>
    <message>
        <source>Actuator too fast</source>
        <translation>Actuator too fast</translation>
    </message>
    <message>
        <source>Too close to a singular pose</source>
        <translation>Too close to a singular pose</translation>
    </message>
    <message>
        <source>Outside the device&apos;s clinical range</source>
        <translation>Outside the device&apos;s clinical range</translation>
    </message>
    <message>
        <source>Outside the patient&apos;s pain-free range</source>
        <translation>Outside the patient&apos;s pain-free range</translation>
    </message>
    <message>
        <source>exercise %1</source>
        <translation>exercise %1</translation>
    </message>
    <message>
        <source>, repetition %1</source>
        <translation>, repetition %1</translation>
    </message>
    <message>
        <source>, %1 to %2</source>
        <translation>, %1 to %2</translation>
    </message>
    <message>
        <source>Beyond the limit by %1.</source>
        <translation>Beyond the limit by %1.</translation>
    </message>
    <message>
        <source>Suggested fix:</source>
        <translation>Suggested fix:</translation>
    </message>
    <message>
        <source>No single setting fixes this one: change the exercise by hand.</source>
        <translation>No single setting fixes this one: change the exercise by hand.</translation>
    </message>
    <message>
        <source>Session report</source>
        <translation>Session report</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>Sport</source>
        <translation>Sport</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Device</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Started</translation>
    </message>
    <message>
        <source>Ended</source>
        <translation>Ended</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>not recorded</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Outcome</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Duration</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Samples</translation>
    </message>
    <message>
        <source>Exercises</source>
        <translation>Exercises</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>Events</translation>
    </message>
    <message>
        <source>None: the run went as planned.</source>
        <translation>None: the run went as planned.</translation>
    </message>
    <message>
        <source>Leg lengths, commanded (solid) and measured (dotted)</source>
        <translation>Leg lengths, commanded (solid) and measured (dotted)</translation>
    </message>
    <message>
        <source>The report could not be written to %1.</source>
        <translation>The report could not be written to %1.</translation>
    </message>
    <message>
        <source>The report could not be moved to %1 (it is in %2).</source>
        <translation>The report could not be moved to %1 (it is in %2).</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>interrupted</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>completed</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>stopped</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>emergency stop</translation>
    </message>
    <message>
        <source>device fault</source>
        <translation>device fault</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>paused</translation>
    </message>
    <message>
        <source>resumed</source>
        <translation>resumed</translation>
    </message>
    <message>
        <source>fault</source>
        <translation>fault</translation>
    </message>
    <message>
        <source>note</source>
        <translation>note</translation>
    </message>
    <message>
        <source>A pose of the plan is not a number (NaN or infinite).</source>
        <translation>A pose of the plan is not a number (NaN or infinite).</translation>
    </message>
    <message>
        <source>Leg %1 would be %2 mm long; its stroke starts at %3 mm.</source>
        <translation>Leg %1 would be %2 mm long; its stroke starts at %3 mm.</translation>
    </message>
    <message>
        <source>Leg %1 would be %2 mm long; its stroke ends at %3 mm.</source>
        <translation>Leg %1 would be %2 mm long; its stroke ends at %3 mm.</translation>
    </message>
    <message>
        <source>The base joint of leg %1 would bend %2°; it allows %3°.</source>
        <translation>The base joint of leg %1 would bend %2°; it allows %3°.</translation>
    </message>
    <message>
        <source>The platform joint of leg %1 would bend %2°; it allows %3°.</source>
        <translation>The platform joint of leg %1 would bend %2°; it allows %3°.</translation>
    </message>
    <message>
        <source>Leg %1 would move at %2 mm/s; the actuators allow %3 mm/s.</source>
        <translation>Leg %1 would move at %2 mm/s; the actuators allow %3 mm/s.</translation>
    </message>
    <message>
        <source>The plan reaches %1; the device&apos;s clinical range stops at %2.</source>
        <translation>The plan reaches %1; the device&apos;s clinical range stops at %2.</translation>
    </message>
    <message>
        <source>The plan reaches %1; the patient&apos;s pain-free range stops at %2.</source>
        <translation>The plan reaches %1; the patient&apos;s pain-free range stops at %2.</translation>
    </message>
    <message>
        <source>Set the glide speed between exercises from %1°/s to %2°/s.</source>
        <translation>Set the glide speed between exercises from %1°/s to %2°/s.</translation>
    </message>
    <message>
        <source>Set %1 from %2 to %3.</source>
        <translation>Set %1 from %2 to %3.</translation>
    </message>
    <message>
        <source>“To” of exercise %1</source>
        <translation>“To” of exercise %1</translation>
    </message>
    <message>
        <source>“From” of exercise %1</source>
        <translation>“From” of exercise %1</translation>
    </message>
    <message>
        <source>the peak speed of exercise %1</source>
        <translation>the peak speed of exercise %1</translation>
    </message>
    <message>
        <source>the time of pose %1 of exercise %2</source>
        <translation>the time of pose %1 of exercise %2</translation>
    </message>
    <message>
        <source>%1 of pose %2 of exercise %3</source>
        <translation>%1 of pose %2 of exercise %3</translation>
    </message>
    <message>
        <source>The session is complete.</source>
        <translation>The session is complete.</translation>
    </message>
    <message>
        <source>Stopped at %1 of the plan; the platform went back to neutral.</source>
        <translation>Stopped at %1 of the plan; the platform went back to neutral.</translation>
    </message>
    <message>
        <source>Emergency stop at %1 of the plan: the platform halted where it was.</source>
        <translation>Emergency stop at %1 of the plan: the platform halted where it was.</translation>
    </message>
    <message>
        <source>Device fault at %1 of the plan: %2. The platform was halted.</source>
        <translation>Device fault at %1 of the plan: %2. The platform was halted.</translation>
    </message>
    <message>
        <source>Kept: run %1 with %2 samples and every event, saved as &quot;%3&quot;; it can be replayed.</source>
        <translation>Kept: run %1 with %2 samples and every event, saved as &quot;%3&quot;; it can be replayed.</translation>
    </message>
    <message>
        <source>The log of run %1 is incomplete: %2. What was written before is kept.</source>
        <translation>The log of run %1 is incomplete: %2. What was written before is kept.</translation>
    </message>
    <message>
        <source>in progress</source>
        <translation>in progress</translation>
    </message>
    <message>
        <source>angle</source>
        <translation>angle</translation>
    </message>
    <message>
        <source>Shrink both ranges of exercise %1 towards neutral to %2 % of their size.</source>
        <translation>Shrink both ranges of exercise %1 towards neutral to %2 % of their size.</translation>
    </message>
    <message>
        <source>the lower end of the dorsiflexion range of exercise %1</source>
        <translation>the lower end of the dorsiflexion range of exercise %1</translation>
    </message>
    <message>
        <source>the upper end of the dorsiflexion range of exercise %1</source>
        <translation>the upper end of the dorsiflexion range of exercise %1</translation>
    </message>
    <message>
        <source>the lower end of the eversion range of exercise %1</source>
        <translation>the lower end of the eversion range of exercise %1</translation>
    </message>
    <message>
        <source>the upper end of the eversion range of exercise %1</source>
        <translation>the upper end of the eversion range of exercise %1</translation>
    </message>
    <message>
        <source>Slow the poses of exercise %1 down: stretch their times by %2 % (the last one from %3 s to %4 s).</source>
        <translation>Slow the poses of exercise %1 down: stretch their times by %2 % (the last one from %3 s to %4 s).</translation>
    </message>
    <message>
        <source>Move pose %1 of exercise %2 towards neutral, to %3 % of its angles.</source>
        <translation>Move pose %1 of exercise %2 towards neutral, to %3 % of its angles.</translation>
    </message>
    <message>
        <source>Actuator overloaded</source>
        <translation>Actuator overloaded</translation>
    </message>
    <message>
        <source>Actuator %1 would have to push or pull %2 N to move and hold the foot here; it is rated for %3 N.</source>
        <translation>Actuator %1 would have to push or pull %2 N to move and hold the foot here; it is rated for %3 N.</translation>
    </message>
    <message>
        <source>The platform would come too close to a position where the actuators lose control of its movement, and could not hold the foot steadily there.</source>
        <translation>The platform would come too close to a position where the actuators lose control of its movement, and could not hold the foot steadily there.</translation>
    </message>
    <message>
        <source>Condition number of the orientation Jacobian: %1 (the bound is %2).</source>
        <translation>Condition number of the orientation Jacobian: %1 (the bound is %2).</translation>
    </message>
    <message>
        <source>Worst value %1 %3, bound %2 %3.</source>
        <translation>Worst value %1 %3, bound %2 %3.</translation>
    </message>
    <message>
        <source>pain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not recorded (no accounts)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device details</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the device layer noted during the run, for the engineer who looks after the platform.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The jog ended; the platform holds where it was left.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The jog did not start: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop during the jog: the platform halted where it was.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device fault during the jog: %1. The platform was halted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ankle pulled off its axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The foot would be carried %1 cm away from where the ankle&apos;s axis is at rest; the strap and the shank can take %2 cm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1/10</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (measured)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (commanded)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain button at %1, at %2; no rating recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain button at %1, at %2; rated %3/10, which reached the stop rule (%4/10).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain button at %1, at %2; rated %3/10.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain before the run: %1; after it: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The Pain button was not pressed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient&apos;s stop rule: stop the session at %1/10.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No range-of-motion assessment was recorded before this run: its plan was checked against the device&apos;s clinical range only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured on the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>entered by hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain-free limits from the assessment of %1 (%2), the one in force when the run started.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planned and reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient&apos;s records could not be read: the planned and reached ranges and the pain are left out of this report.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left foot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>right foot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped before anything moved: the run&apos;s log could not be written (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopping: the run&apos;s log could not be written (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped by the clinician before anything moved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped by the clinician; the platform returns to neutral.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not rated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pre-session checklist: foot on the platform confirmed: %1 (%2); foot strapped: %3; pain-free limits confirmed today: %4; pain before: %5.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain button pressed at %1 (commanded; no current measurement). The platform slows to a hold.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain button pressed at %1 (commanded), measured %2. The platform slows to a hold.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The jog ended at %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range marked: %1 stops at %2° (measured).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The run started at %1 of the plan&apos;s speed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed set to %1 of the plan&apos;s (was %2) at %3 of the plan.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused at %1 of the plan.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resumed at %1 of the plan.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back at neutral after the stop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop pressed: the platform halted where it was.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device fault: the platform was halted (the device layer says: %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The jog ended before it moved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Foot on the platform: %1 (the plan is mirrored onto the platform for it).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The foot on the platform (%1) is not the patient&apos;s recorded injured side (%2); confirmed by the clinician.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pain before the run could not be stored on its own: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain rated %1/10.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain %1/10 reaches the patient&apos;s stop rule (%2/10): the session is stopped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device profile changed from %1 to %2, confirmed although it allows more (%3 limits looser; the Settings screen listed them).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog at %1°/s; %2 on the platform.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not started: the run&apos;s log could not be opened (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the device heard nothing from the console in time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a command beyond an actuator&apos;s stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a command faster than the actuators may move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an actuator stalled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>too many garbled messages from the console</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the hardware stop button</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>its queue of timed commands ran dry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a timed command its queue could not take</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an internal fault of its controller</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the device reported %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the device halted itself without saying why</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the device&apos;s answer could not be believed (its lengths, clock or state)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the console&apos;s safety limiter refused a command, which never reached the device, and halted it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the connection to the device failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the device did not answer for %1 ms (the bound is %2 ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the device stopped answering</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>actuator %1 did not follow its command: %2 mm off (the bound is %3 mm), a stalled actuator or a drifting sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the console fell behind the device&apos;s queue of timed commands</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>homing did not finish within %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the platform&apos;s pose could not be told from its measured lengths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the device&apos;s clock was not known yet, so nothing could be queued</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the device cannot play this run as it is set up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the console&apos;s own program failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device fault: %1. The platform was halted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Audit trail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ended at entry %1 (hash %2) when this report was made; an administrator checks that no entry after it was removed with “talus-cli audit verify --anchor %1:%2”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>moving</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>holding a position, ready to move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>idle, not homed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>homing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>THE DEVICE DID NOT CONFIRM THAT IT STOPPED: it answered the stop saying it is %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>THE DEVICE DID NOT CONFIRM THAT IT STOPPED: the stop could not be sent to it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>THE DEVICE DID NOT CONFIRM THAT IT STOPPED: the connection failed before it answered</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>THE DEVICE DID NOT CONFIRM THAT IT STOPPED: no answer to the stop within %1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>actuator %1 made %2 % of the %3 mm it was commanded to move: the platform did not follow the motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the device did not say it holds at the end of the motion within %1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1. Use the platform&apos;s hardware emergency stop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (at %2 of the plan). Press the platform&apos;s hardware emergency stop now, or switch the platform off.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (during the jog). Press the platform&apos;s hardware emergency stop now, or switch the platform off.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop by the program: the console closed while the run played and halted the platform itself; nobody pressed the stop.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::AccountsPanel</name>
    <message>
        <source>%1 is this database&apos;s admin and is logged in.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User accounts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No database is open: its accounts are shown once one is.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a user</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Role</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pass&amp;word</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Confir&amp;m password</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add &amp;user</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New pa&amp;ssword</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R&amp;epeat new password</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Se&amp;t password</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The accounts cannot be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a user to set a password</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Password of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The two passwords differ; nobody was added.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 was added (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nobody was added: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The two passwords differ; the password was not changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The password of %1 was changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The password was not changed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only an admin adds users, sets another user&apos;s password, or changes a user&apos;s role or account.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a user to change their account</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Account of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 may log in again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 may no longer log in; what they recorded keeps their name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The account was not changed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is now %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The role was not changed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disa&amp;ble account</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ena&amp;ble account</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove admin rig&amp;hts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Give admin rig&amp;hts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Your own account: another admin changes it</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::AcknowledgePanel</name>
    <message>
        <source>Check the patient, then acknowledge</source>
        <translation>Check the patient, then acknowledge</translation>
    </message>
    <message>
        <source>&amp;Acknowledge:
the patient is checked</source>
        <translation>&amp;Acknowledge:
the patient is checked</translation>
    </message>
    <message>
        <source>Alt+A, or Tab to it and Enter. Home and Start stay off until then.</source>
        <translation>Alt+A, or Tab to it and Enter. Home and Start stay off until then.</translation>
    </message>
    <message>
        <source>A device fault halted the platform while it was homing: %1.</source>
        <translation>A device fault halted the platform while it was homing: %1.</translation>
    </message>
    <message>
        <source>The emergency stop halted the platform while it was homing.</source>
        <translation>The emergency stop halted the platform while it was homing.</translation>
    </message>
    <message>
        <source>A device fault halted the platform at %1 of the plan: %2.</source>
        <translation>A device fault halted the platform at %1 of the plan: %2.</translation>
    </message>
    <message>
        <source>The emergency stop halted the platform at %1 of the plan.</source>
        <translation>The emergency stop halted the platform at %1 of the plan.</translation>
    </message>
    <message>
        <source>Ask the patient about pain and look at the ankle and the foot: the platform stopped where it was, and may hold the ankle there.</source>
        <translation>Ask the patient about pain and look at the ankle and the foot: the platform stopped where it was, and may hold the ankle there.</translation>
    </message>
    <message>
        <source>If the ankle is held in an uncomfortable position, loosen the straps and lift the foot off the plate before anything moves again.</source>
        <translation>If the ankle is held in an uncomfortable position, loosen the straps and lift the foot off the plate before anything moves again.</translation>
    </message>
    <message>
        <source>Check that nothing touches or blocks the platform and its three actuators.</source>
        <translation>Check that nothing touches or blocks the platform and its three actuators.</translation>
    </message>
    <message>
        <source>The device reported a fault: it will be homed again before the next run. If the same fault comes back, do not use the platform and call its technician.</source>
        <translation>The device reported a fault: it will be homed again before the next run. If the same fault comes back, do not use the platform and call its technician.</translation>
    </message>
    <message>
        <source>Then press Acknowledge. Home and Start stay off until you do.</source>
        <translation>Then press Acknowledge. Home and Start stay off until you do.</translation>
    </message>
    <message>
        <source>THE DEVICE DID NOT CONFIRM THAT IT STOPPED. Press the platform&apos;s hardware emergency stop now, or switch the platform off.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>First press the platform&apos;s hardware emergency stop, or switch the platform off: the console sent its stop, but the device did not say that it stopped, and it may still move.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::BoundedTraceChart</name>
    <message>
        <source>time (s)</source>
        <translation type="unfinished">time (s)</translation>
    </message>
</context>
<context>
    <name>talus::ui::CaitForm</name>
    <message>
        <source>1. I have pain in my ankle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Never</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>During sport</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Running on uneven surfaces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Running on level surfaces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Walking on uneven surfaces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Walking on level surfaces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>2. My ankle feels UNSTABLE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sometimes during sport (not every time)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frequently during sport (every time)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sometimes during daily activity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frequently during daily activity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3. When I make SHARP turns, my ankle feels UNSTABLE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sometimes when running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Often when running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When walking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>4. When going down the stairs, my ankle feels UNSTABLE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>If I go fast</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Occasionally</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Always</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>5. My ankle feels UNSTABLE when standing on ONE leg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>On the ball of my foot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With my foot flat</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>6. My ankle feels UNSTABLE when</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I hop from side to side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I hop on the spot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When I jump</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>7. My ankle feels UNSTABLE when</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I run on uneven surfaces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I jog on uneven surfaces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I walk on uneven surfaces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I walk on a flat surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>8. TYPICALLY, when I start to roll over (or &quot;twist&quot;) on my ankle, I can stop it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Immediately</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Often</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sometimes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I have never rolled over on my ankle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>9. After a TYPICAL incident of my ankle rolling over, my ankle returns to &quot;normal&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Almost immediately</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Less than one day</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1-2 days</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>More than 2 days</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ankle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left ankle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right ankle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation type="unfinished">Choose…</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation type="unfinished">%1 (%2)</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation type="unfinished">Notes</translation>
    </message>
    <message>
        <source>Record CA&amp;IT</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n item(s) still to answer.</source>
        <translation>
            <numerusform>%n item still to answer.</numerusform>
            <numerusform>%n items still to answer.</numerusform>
        </translation>
    </message>
    <message>
        <source>CAIT %1/30: %2 or less suggests functional ankle instability (Wright et al. 2014; Hiller et al. 2006 used 27).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CAIT %1/30: above %2, no functional instability suggested.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::ClinicalLabels</name>
    <message>
        <source>Abduction / adduction</source>
        <translation>Abduction / adduction</translation>
    </message>
    <message>
        <source>Dorsiflexion / plantarflexion</source>
        <translation>Dorsiflexion / plantarflexion</translation>
    </message>
    <message>
        <source>Eversion / inversion</source>
        <translation>Eversion / inversion</translation>
    </message>
    <message>
        <source>Abduction</source>
        <translation>Abduction</translation>
    </message>
    <message>
        <source>Dorsiflexion</source>
        <translation>Dorsiflexion</translation>
    </message>
    <message>
        <source>Eversion</source>
        <translation>Eversion</translation>
    </message>
    <message>
        <source>Adduction</source>
        <translation>Adduction</translation>
    </message>
    <message>
        <source>Plantarflexion</source>
        <translation>Plantarflexion</translation>
    </message>
    <message>
        <source>Inversion</source>
        <translation>Inversion</translation>
    </message>
    <message>
        <source>0.0° (neutral)</source>
        <translation>0.0° (neutral)</translation>
    </message>
    <message>
        <source>%1° %2</source>
        <translation>%1° %2</translation>
    </message>
    <message>
        <source>%1° to %2°</source>
        <translation>%1° to %2°</translation>
    </message>
    <message>
        <source>The pose is not a number (NaN or infinite angle).</source>
        <translation>The pose is not a number (NaN or infinite angle).</translation>
    </message>
    <message>
        <source>Leg %1 would be %2 mm long, %3 mm shorter than its shortest stroke (%4 mm).</source>
        <translation>Leg %1 would be %2 mm long, %3 mm shorter than its shortest stroke (%4 mm).</translation>
    </message>
    <message>
        <source>Leg %1 would be %2 mm long, %3 mm beyond its longest stroke (%4 mm).</source>
        <translation>Leg %1 would be %2 mm long, %3 mm beyond its longest stroke (%4 mm).</translation>
    </message>
    <message>
        <source>The base joint of leg %1 would bend %2°, beyond its limit of %3°.</source>
        <translation>The base joint of leg %1 would bend %2°, beyond its limit of %3°.</translation>
    </message>
    <message>
        <source>The platform joint of leg %1 would bend %2°, beyond its limit of %3°.</source>
        <translation>The platform joint of leg %1 would bend %2°, beyond its limit of %3°.</translation>
    </message>
</context>
<context>
    <name>talus::ui::ComposerScreen</name>
    <message>
        <source>Exercise</source>
        <translation>Exercise</translation>
    </message>
    <message>
        <source>Checking every pose…</source>
        <translation>Checking every pose…</translation>
    </message>
    <message>
        <source>Protocol templates shipped with the console</source>
        <translation>Protocol templates shipped with the console</translation>
    </message>
    <message>
        <source>New empty plan</source>
        <translation>New empty plan</translation>
    </message>
    <message>
        <source>Plans saved for this patient</source>
        <translation>Plans saved for this patient</translation>
    </message>
    <message>
        <source>Open plan</source>
        <translation>Open plan</translation>
    </message>
    <message>
        <source>Plans (*.json)</source>
        <translation>Plans (*.json)</translation>
    </message>
    <message>
        <source>Save plan</source>
        <translation>Save plan</translation>
    </message>
    <message>
        <source>Warm-up</source>
        <translation>Warm-up</translation>
    </message>
    <message>
        <source> reps</source>
        <translation> reps</translation>
    </message>
    <message>
        <source> % of range</source>
        <translation> % of range</translation>
    </message>
    <message>
        <source>Plan name</source>
        <translation>Plan name</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>Rate</translation>
    </message>
    <message>
        <source>Glide speed between exercises</source>
        <translation>Glide speed between exercises</translation>
    </message>
    <message>
        <source>Exercises</source>
        <translation>Exercises</translation>
    </message>
    <message>
        <source>Whole session</source>
        <translation>Whole session</translation>
    </message>
    <message>
        <source>This plan is now the one the Run screen will play.</source>
        <translation>This plan is now the one the Run screen will play.</translation>
    </message>
    <message>
        <source>%1 (cannot be read)</source>
        <translation>%1 (cannot be read)</translation>
    </message>
    <message>
        <source>The patient&apos;s plans cannot be read: %1</source>
        <translation>The patient&apos;s plans cannot be read: %1</translation>
    </message>
    <message>
        <source>Choose a template first.</source>
        <translation>Choose a template first.</translation>
    </message>
    <message>
        <source>Saved to %1.</source>
        <translation>Saved to %1.</translation>
    </message>
    <message>
        <source>Choose a patient on the Patients screen first.</source>
        <translation>Choose a patient on the Patients screen first.</translation>
    </message>
    <message>
        <source>Saved for %1.</source>
        <translation>Saved for %1.</translation>
    </message>
    <message>
        <source>No database is open.</source>
        <translation>No database is open.</translation>
    </message>
    <message>
        <source>Change %1</source>
        <translation>Change %1</translation>
    </message>
    <message>
        <source>Add exercise</source>
        <translation>Add exercise</translation>
    </message>
    <message>
        <source>Duplicate exercise %1</source>
        <translation>Duplicate exercise %1</translation>
    </message>
    <message>
        <source>The 3D view cannot play this plan: %1</source>
        <translation>The 3D view cannot play this plan: %1</translation>
    </message>
    <message>
        <source>%1 long, %2 poses checked in %3 ms.</source>
        <translation>%1 long, %2 poses checked in %3 ms.</translation>
    </message>
    <message>
        <source>Every pose is valid.</source>
        <translation>Every pose is valid.</translation>
    </message>
    <message numerus="yes">
        <source>%n invalid stretch(es): click a red band to see why.</source>
        <translation>
            <numerusform>%n invalid stretch(es): click a red band to see why.</numerusform>
            <numerusform>%n invalid stretch(es): click a red band to see why.</numerusform>
        </translation>
    </message>
    <message>
        <source>Apply fix: %1</source>
        <translation>Apply fix: %1</translation>
    </message>
    <message>
        <source>The suggested fix cannot be applied: %1</source>
        <translation>The suggested fix cannot be applied: %1</translation>
    </message>
    <message>
        <source>Remove exercise %1</source>
        <translation>Remove exercise %1</translation>
    </message>
    <message>
        <source>Move exercise %1 to %2</source>
        <translation>Move exercise %1 to %2</translation>
    </message>
    <message>
        <source>Change %1 of exercise %2</source>
        <translation>Change %1 of exercise %2</translation>
    </message>
    <message>
        <source>Start from &amp;template</source>
        <translation>Start from &amp;template</translation>
    </message>
    <message>
        <source>&amp;New empty plan</source>
        <translation>&amp;New empty plan</translation>
    </message>
    <message>
        <source>&amp;Open file…</source>
        <translation>&amp;Open file…</translation>
    </message>
    <message>
        <source>&amp;Save file…</source>
        <translation>&amp;Save file…</translation>
    </message>
    <message>
        <source>Op&amp;en</source>
        <translation>Op&amp;en</translation>
    </message>
    <message>
        <source>Save for &amp;patient</source>
        <translation>Save for &amp;patient</translation>
    </message>
    <message>
        <source>Un&amp;do</source>
        <translation>Un&amp;do</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Redo</translation>
    </message>
    <message>
        <source>&amp;Add</source>
        <translation>&amp;Add</translation>
    </message>
    <message>
        <source>Dup&amp;licate</source>
        <translation>Dup&amp;licate</translation>
    </message>
    <message>
        <source>Re&amp;move</source>
        <translation>Re&amp;move</translation>
    </message>
    <message>
        <source>&amp;Up</source>
        <translation>&amp;Up</translation>
    </message>
    <message>
        <source>Do&amp;wn</source>
        <translation>Do&amp;wn</translation>
    </message>
    <message>
        <source>Apply suggested &amp;fix</source>
        <translation>Apply suggested &amp;fix</translation>
    </message>
    <message>
        <source>Use t&amp;his plan for the run</source>
        <translation>Use t&amp;his plan for the run</translation>
    </message>
    <message>
        <source>The plan was not saved.</source>
        <translation>The plan was not saved.</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Unsaved changes</translation>
    </message>
    <message>
        <source>The plan “%1” has changes that are not saved.</source>
        <translation>The plan “%1” has changes that are not saved.</translation>
    </message>
    <message>
        <source>Save them before the plan is replaced?</source>
        <translation>Save them before the plan is replaced?</translation>
    </message>
    <message numerus="yes">
        <source>%n limit(s) broken at once here:</source>
        <translation>
            <numerusform>%n limit broken at once here:</numerusform>
            <numerusform>%n limits broken at once here:</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Save</translation>
    </message>
    <message>
        <source>&amp;Discard</source>
        <translation>&amp;Discard</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Cancel</translation>
    </message>
    <message>
        <source>Hide details</source>
        <translation>Hide details</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Details</translation>
    </message>
    <message>
        <source>Leg lengths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actuator force</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ankle shift</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hardest-working actuator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>actuators&apos; rating</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>over the rating</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>force (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The force the most loaded actuator needs to move and hold the foot at each moment of the session (the foot&apos;s and the platform&apos;s weight, and the ankle resisting the movement), against what the actuators are rated for.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ankle carried off its axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>most the strap and shank take</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>beyond it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shift (cm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The platform turns about a point below the foot, the ankle about its own axis above the plate: the strapped foot is carried this far from where the ankle&apos;s axis is at rest.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::ConsoleSession</name>
    <message>
        <source>admin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Locked: %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Logged in: %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nobody is logged in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No user accounts: anyone here sees and changes every patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The account %1 was disabled by an admin (on this console or another), and was logged out.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::CornerEmergencyStop</name>
    <message>
        <source>EMERGENCY STOP (Space or Esc)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::DeviceActivityIndicator</name>
    <message>
        <source>⚠ Halted: check the patient, then acknowledge on the Run screen</source>
        <translation>⚠ Halted: check the patient, then acknowledge on the Run screen</translation>
    </message>
    <message>
        <source>Go to the Run screen</source>
        <translation>Go to the Run screen</translation>
    </message>
    <message>
        <source>● Run in progress</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>● Homing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>⚠ STOP NOT CONFIRMED: use the platform&apos;s hardware emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::DialogGuard</name>
    <message>
        <source>Not while the device can move: that window would wait for an answer and block the on-screen EMERGENCY STOP. Do it once the run or the homing move has ended.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::ExerciseEditor</name>
    <message>
        <source>Peak speed</source>
        <translation>Peak speed</translation>
    </message>
    <message>
        <source>What the patient should feel, cues, ...</source>
        <translation>What the patient should feel, cues, ...</translation>
    </message>
    <message>
        <source>Movement</source>
        <translation>Movement</translation>
    </message>
    <message>
        <source>Repetitions</source>
        <translation>Repetitions</translation>
    </message>
    <message>
        <source>Hold at each end</source>
        <translation>Hold at each end</translation>
    </message>
    <message>
        <source>Rest afterwards</source>
        <translation>Rest afterwards</translation>
    </message>
    <message>
        <source>Motion</source>
        <translation>Motion</translation>
    </message>
    <message>
        <source>Acceleration</source>
        <translation>Acceleration</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notes</translation>
    </message>
    <message>
        <source>From</source>
        <translation>From</translation>
    </message>
    <message>
        <source>To</source>
        <translation>To</translation>
    </message>
    <message>
        <source>to</source>
        <translation>to</translation>
    </message>
    <message>
        <source>Dorsiflexion (+) / plantarflexion (−)</source>
        <translation>Dorsiflexion (+) / plantarflexion (−)</translation>
    </message>
    <message>
        <source>Eversion (+) / inversion (−)</source>
        <translation>Eversion (+) / inversion (−)</translation>
    </message>
    <message>
        <source>Abduction (°)</source>
        <translation>Abduction (°)</translation>
    </message>
    <message>
        <source>Dorsiflexion (°)</source>
        <translation>Dorsiflexion (°)</translation>
    </message>
    <message>
        <source>Eversion (°)</source>
        <translation>Eversion (°)</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Time (s)</translation>
    </message>
    <message>
        <source>Add pose</source>
        <translation>Add pose</translation>
    </message>
    <message>
        <source>Remove pose</source>
        <translation>Remove pose</translation>
    </message>
    <message>
        <source>Not a number</source>
        <translation>Not a number</translation>
    </message>
</context>
<context>
    <name>talus::ui::FaultBanner</name>
    <message>
        <source>Dismiss</source>
        <translation>Dismiss</translation>
    </message>
</context>
<context>
    <name>talus::ui::FirstAdminPanel</name>
    <message>
        <source>User accounts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This database has no user accounts yet. Create its admin account now: from then on the console asks who is working, locks when left idle, and records who made each plan, assessment and run.
Without accounts the console works as before: anyone at this computer sees and changes every patient, and nothing records who did it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Admin&apos;s user name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Password</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Password again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create admin and log in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use without accounts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No database is open: no account can be made.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The two passwords differ; nothing was changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No account was made: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::JogPanel</name>
    <message>
        <source>▲ Dorsiflexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>▼ Plantarflexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>▶ Eversion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>◀ Inversion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>⇞ Abduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>⇟ Adduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog and measure the range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to move (%1 while the jog runs); let go to stop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save as assessment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record the marks as the patient&apos;s range of motion, measured on the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actuator %1 longer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actuator %1 shorter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End &amp;jog</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Jog</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: marked at %2° (measured).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recorded as the patient&apos;s range of motion, measured on the device at %1°/s. Plans for this patient are now checked against it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog speed: how fast a held direction turns the foot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Home first if needed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only with the foot off the platform: a device that is not homed and holding is reset and homed before the jog. Leave this off with the foot strapped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where the patient says stop: the measured angle becomes the limit of the direction being jogged (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Service</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One actuator at a time, for service, in place of the foot&apos;s directions</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::KeyBindingTableModel</name>
    <message>
        <source>Where</source>
        <translation>Where</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>Keys</translation>
    </message>
    <message>
        <source>What it does</source>
        <translation>What it does</translation>
    </message>
</context>
<context>
    <name>talus::ui::KeyBindings</name>
    <message>
        <source>Every screen</source>
        <translation>Every screen</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Patients</translation>
    </message>
    <message>
        <source>Composer</source>
        <translation>Composer</translation>
    </message>
    <message>
        <source>Composer, 3D view, Replay and progress</source>
        <translation>Composer, 3D view, Replay and progress</translation>
    </message>
    <message>
        <source>3D view</source>
        <translation>3D view</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <source>Replay and progress</source>
        <translation>Replay and progress</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Settings</translation>
    </message>
    <message>
        <source>Show Patients</source>
        <translation>Show Patients</translation>
    </message>
    <message>
        <source>Show Composer</source>
        <translation>Show Composer</translation>
    </message>
    <message>
        <source>Show 3D view</source>
        <translation>Show 3D view</translation>
    </message>
    <message>
        <source>Show Run</source>
        <translation>Show Run</translation>
    </message>
    <message>
        <source>Show Replay and progress</source>
        <translation>Show Replay and progress</translation>
    </message>
    <message>
        <source>Show Workspace</source>
        <translation>Show Workspace</translation>
    </message>
    <message>
        <source>Show Settings</source>
        <translation>Show Settings</translation>
    </message>
    <message>
        <source>This list of keys</source>
        <translation>This list of keys</translation>
    </message>
    <message>
        <source>Search the patients</source>
        <translation>Search the patients</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>New patient</translation>
    </message>
    <message>
        <source>Save the patient (Enter in the patient&apos;s fields)</source>
        <translation>Save the patient (Enter in the patient&apos;s fields)</translation>
    </message>
    <message>
        <source>Record the assessment (Enter in its fields)</source>
        <translation>Record the assessment (Enter in its fields)</translation>
    </message>
    <message>
        <source>Start from the chosen template</source>
        <translation>Start from the chosen template</translation>
    </message>
    <message>
        <source>New empty plan</source>
        <translation>New empty plan</translation>
    </message>
    <message>
        <source>Open a plan file</source>
        <translation>Open a plan file</translation>
    </message>
    <message>
        <source>Save the plan to a file</source>
        <translation>Save the plan to a file</translation>
    </message>
    <message>
        <source>Open the chosen plan of the patient</source>
        <translation>Open the chosen plan of the patient</translation>
    </message>
    <message>
        <source>Save the plan for the patient</source>
        <translation>Save the plan for the patient</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Undo</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Redo</translation>
    </message>
    <message>
        <source>Add an exercise after the chosen one</source>
        <translation>Add an exercise after the chosen one</translation>
    </message>
    <message>
        <source>Duplicate the chosen exercise</source>
        <translation>Duplicate the chosen exercise</translation>
    </message>
    <message>
        <source>Remove the chosen exercise</source>
        <translation>Remove the chosen exercise</translation>
    </message>
    <message>
        <source>Move the chosen exercise up</source>
        <translation>Move the chosen exercise up</translation>
    </message>
    <message>
        <source>Move the chosen exercise down</source>
        <translation>Move the chosen exercise down</translation>
    </message>
    <message>
        <source>Apply the suggested fix of the chosen violation</source>
        <translation>Apply the suggested fix of the chosen violation</translation>
    </message>
    <message>
        <source>Use this plan for the run</source>
        <translation>Use this plan for the run</translation>
    </message>
    <message>
        <source>Play or pause the preview</source>
        <translation>Play or pause the preview</translation>
    </message>
    <message>
        <source>Open a plan file to play</source>
        <translation>Open a plan file to play</translation>
    </message>
    <message>
        <source>Back to neutral</source>
        <translation>Back to neutral</translation>
    </message>
    <message>
        <source>Home the device</source>
        <translation>Home the device</translation>
    </message>
    <message>
        <source>Start the run</source>
        <translation>Start the run</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Resume</translation>
    </message>
    <message>
        <source>Stop (slow down, back to neutral)</source>
        <translation>Stop (slow down, back to neutral)</translation>
    </message>
    <message>
        <source>Acknowledge a stop, once the patient is checked</source>
        <translation>Acknowledge a stop, once the patient is checked</translation>
    </message>
    <message>
        <source>Export the run to CSV</source>
        <translation>Export the run to CSV</translation>
    </message>
    <message>
        <source>Session report (PDF)</source>
        <translation>Session report (PDF)</translation>
    </message>
    <message>
        <source>Apply the settings</source>
        <translation>Apply the settings</translation>
    </message>
    <message>
        <source>Pain: slow to a hold and log the pose (during a run)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every screen with a 3D view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera from the front</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera from the side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera from above</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Free orbit (drag to turn the view)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show or hide the reachable envelope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slower: 5 % less of the plan&apos;s speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faster: 5 % more, up to the plan&apos;s own speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the database file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a device profile file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start or end a jog</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog toward dorsiflexion (while a jog runs)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog toward plantarflexion (while a jog runs)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog toward eversion (while a jog runs)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog toward inversion (while a jog runs)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog toward abduction (while a jog runs)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold to jog toward adduction (while a jog runs)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark the range where the patient says stop, in the direction last jogged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop while the device can move: Esc always, Space whenever the focus is not in a text field (there it types a space)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::KeyboardHelp</name>
    <message>
        <source>Keyboard</source>
        <translation>Keyboard</translation>
    </message>
    <message>
        <source>Every action has a key. A screen&apos;s keys work while that screen is shown; Tab and Shift+Tab move between fields and buttons, Space or Enter presses the button that has the focus, and an underlined letter with Alt presses that button.</source>
        <translation>Every action has a key. A screen&apos;s keys work while that screen is shown; Tab and Shift+Tab move between fields and buttons, Space or Enter presses the button that has the focus, and an underlined letter with Alt presses that button.</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Close</translation>
    </message>
</context>
<context>
    <name>talus::ui::LegLengthChart</name>
    <message>
        <source>leg %1</source>
        <translation>leg %1</translation>
    </message>
    <message>
        <source>measured (dotted)</source>
        <translation>measured (dotted)</translation>
    </message>
    <message>
        <source>stroke limits</source>
        <translation>stroke limits</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>time (s)</translation>
    </message>
    <message>
        <source>length (mm)</source>
        <translation>length (mm)</translation>
    </message>
</context>
<context>
    <name>talus::ui::LockScreen</name>
    <message>
        <source>Log in to use the console.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Locked after a while without use. %1, type your password to go on where you left off.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Log out (another user logs in)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP
(Space or Esc)</source>
        <translation type="unfinished">EMERGENCY STOP
(Space or Esc)</translation>
    </message>
</context>
<context>
    <name>talus::ui::LoginPanel</name>
    <message>
        <source>User name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Password</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Log in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No database is open: nobody can log in.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type your user name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not logged in: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::MainWindow</name>
    <message>
        <source>Talus – ankle rehabilitation console</source>
        <translation>Talus – ankle rehabilitation console</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Patients</translation>
    </message>
    <message>
        <source>Composer</source>
        <translation>Composer</translation>
    </message>
    <message>
        <source>3D view</source>
        <translation>3D view</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <source>Replay and progress</source>
        <translation>Replay and progress</translation>
    </message>
    <message>
        <source>Workspace</source>
        <translation>Workspace</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Settings</translation>
    </message>
    <message>
        <source>The plan “%1” cannot be played back: %2</source>
        <translation>The plan “%1” cannot be played back: %2</translation>
    </message>
    <message>
        <source>Device profile: %1 · Database: %2</source>
        <translation>Device profile: %1 · Database: %2</translation>
    </message>
    <message>
        <source>actuator speed %1 → %2 m/s</source>
        <translation>actuator speed %1 → %2 m/s</translation>
    </message>
    <message>
        <source>%1 down to %2 (%3 in use)</source>
        <translation>%1 down to %2 (%3 in use)</translation>
    </message>
    <message>
        <source>%1 up to %2 (%3 in use)</source>
        <translation>%1 up to %2 (%3 in use)</translation>
    </message>
    <message>
        <source>shortest leg %1 → %2 mm</source>
        <translation>shortest leg %1 → %2 mm</translation>
    </message>
    <message>
        <source>longest leg %1 → %2 mm</source>
        <translation>longest leg %1 → %2 mm</translation>
    </message>
    <message>
        <source>the device profile “%1” allows more than “%2”, the one in use: %3. Make sure the device and the patients it treats can take that, then press Apply again to use it.</source>
        <translation>the device profile “%1” allows more than “%2”, the one in use: %3. Make sure the device and the patients it treats can take that, then press Apply again to use it.</translation>
    </message>
    <message>
        <source>Help</source>
        <translation>Help</translation>
    </message>
    <message>
        <source>Keyboard…</source>
        <translation>Keyboard…</translation>
    </message>
    <message>
        <source>there is no database at %1, and no new one was made. The database %2 stays open.</source>
        <translation>there is no database at %1, and no new one was made. The database %2 stays open.</translation>
    </message>
    <message>
        <source>New clinic database?</source>
        <translation>New clinic database?</translation>
    </message>
    <message>
        <source>There is no clinic database at %1.</source>
        <translation>There is no clinic database at %1.</translation>
    </message>
    <message>
        <source>Create a new, empty database there? The patients, plans and runs of %1 will not be in it. To correct the path, choose “Do not create”.</source>
        <translation>Create a new, empty database there? The patients, plans and runs of %1 will not be in it. To correct the path, choose “Do not create”.</translation>
    </message>
    <message>
        <source>Create new database</source>
        <translation>Create new database</translation>
    </message>
    <message>
        <source>Do not create</source>
        <translation>Do not create</translation>
    </message>
    <message>
        <source>none open (see Settings)</source>
        <translation>none open (see Settings)</translation>
    </message>
    <message>
        <source>Create a new, empty database there? If the path is mistyped (--database) or the drive that holds the clinic&apos;s database is not mounted, choose “Quit”, put that right and start again.</source>
        <translation>Create a new, empty database there? If the path is mistyped (--database) or the drive that holds the clinic&apos;s database is not mounted, choose “Quit”, put that right and start again.</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Quit</translation>
    </message>
    <message>
        <source>only an admin may change the device profile (%1 is a therapist).</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n run log(s) wait outside the database (saved while it could not take them): import them in Settings, under “Run logs waiting outside the database”.</source>
        <translation>
            <numerusform>%n run log waits outside the database (saved while it could not take it): import it in Settings, under “Run logs waiting outside the database”.</numerusform>
            <numerusform>%n run logs wait outside the database (saved while it could not take them): import them in Settings, under “Run logs waiting outside the database”.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n run log(s) saved outside the database while it could not take them were added to their runs (Settings says what each held).</source>
        <translation>
            <numerusform>%n run log saved outside the database while it could not take it was added to its run (Settings says what it held).</numerusform>
            <numerusform>%n run logs saved outside the database while it could not take them were added to their runs (Settings says what each held).</numerusform>
        </translation>
    </message>
    <message>
        <source>The audit trail of this database is not as this console saw it on %1: %2. Entries were removed or rewritten, or the database was restored from an older copy. This is now recorded in the trail; tell the clinic&apos;s admin.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The audit trail of this database is broken at entry %1: %2. Tell the clinic&apos;s admin (talus-cli audit verify says the same).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The audit trail could not be checked against what this console saw of it: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The console stays open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The console does not close while the device can move.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Closing now would halt the run or the homing move with the patient on the platform. Stop the run (Stop, or EMERGENCY STOP) or let it finish, check the patient, then close the console.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OK</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::OutcomeProgressChart</name>
    <message>
        <source>Pain and CAIT over time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>date</source>
        <translation type="unfinished">date</translation>
    </message>
    <message>
        <source>pain (0-10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CAIT (0-30)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pain before the run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pain after the run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CAIT, left ankle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CAIT, right ankle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CAIT %1: instability suggested</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain button during the run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pain stop (reached the stop rule)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::PainPanel</name>
    <message>
        <source>abduction %1°, dorsiflexion %2°, eversion %3°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pai&amp;n: hold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient reports pain: the platform slows to a hold and the pose is logged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain now (0-10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record the ratin&amp;g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain after the run (0-10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record pain aft&amp;er</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop rule: the session stops when pain reaches %1/10.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No pain stop rule for this patient (set one on the Patients screen).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run %1 ended: ask the patient&apos;s pain now and record it as the pain after the run.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No run is playing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The platform is holding, but the pain event could not be stored: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain at %1 (measured %2): the platform is slowing to a hold. Ask the patient&apos;s rating and record it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain at %1: the platform is slowing to a hold. Ask the patient&apos;s rating and record it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain %1/10 reaches the stop rule (%2): the session is stopping, back to neutral.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain %1/10 recorded. Resume when the patient is ready, or stop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rating was not recorded: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain after run %1: %2/10, recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pain after the run was not recorded: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::PainRuleEditor</name>
    <message>
        <source>Stop the session when pain reaches</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>/10</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set stop r&amp;ule</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::PatientForm</name>
    <message>
        <source>e.g. LIM-0042 (no real names here)</source>
        <translation>e.g. LIM-0042 (no real names here)</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unknown</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>not recorded</translation>
    </message>
    <message>
        <source>left</source>
        <translation>left</translation>
    </message>
    <message>
        <source>right</source>
        <translation>right</translation>
    </message>
    <message>
        <source>Code</source>
        <translation>Code</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Year of birth</source>
        <translation>Year of birth</translation>
    </message>
    <message>
        <source>Sport</source>
        <translation>Sport</translation>
    </message>
    <message>
        <source>Injured side</source>
        <translation>Injured side</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notes</translation>
    </message>
    <message>
        <source>The code is required: a pseudonymous code that identifies the patient.</source>
        <translation>The code is required: a pseudonymous code that identifies the patient.</translation>
    </message>
    <message>
        <source>&amp;Save changes</source>
        <translation>&amp;Save changes</translation>
    </message>
    <message>
        <source>&amp;Add patient</source>
        <translation>&amp;Add patient</translation>
    </message>
    <message>
        <source>Ankle axis height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the device&apos;s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The ankle&apos;s axis (the tip of the outer ankle bone) above the foot plate. The platform turns below the foot, so the higher the ankle, the farther each pose pulls it off its axis; plans are checked for it.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::PatientTableModel</name>
    <message>
        <source>Code</source>
        <translation>Code</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Born</source>
        <translation>Born</translation>
    </message>
    <message>
        <source>Sport</source>
        <translation>Sport</translation>
    </message>
    <message>
        <source>Injured side</source>
        <translation>Injured side</translation>
    </message>
    <message>
        <source>left</source>
        <translation>left</translation>
    </message>
    <message>
        <source>right</source>
        <translation>right</translation>
    </message>
</context>
<context>
    <name>talus::ui::PatientsScreen</name>
    <message>
        <source>Search by code, name or sport</source>
        <translation>Search by code, name or sport</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>New patient</translation>
    </message>
    <message>
        <source>Double-click a run to replay it</source>
        <translation>Double-click a run to replay it</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>Range-of-motion assessment</source>
        <translation>Range-of-motion assessment</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Runs</translation>
    </message>
    <message>
        <source>No database is open: choose one in Settings.</source>
        <translation>No database is open: choose one in Settings.</translation>
    </message>
    <message>
        <source>The patients cannot be read: %1</source>
        <translation>The patients cannot be read: %1</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>The assessments cannot be read: %1</source>
        <translation>The assessments cannot be read: %1</translation>
    </message>
    <message>
        <source>The runs cannot be read: %1</source>
        <translation>The runs cannot be read: %1</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>Saved %1.</translation>
    </message>
    <message>
        <source>Added %1.</source>
        <translation>Added %1.</translation>
    </message>
    <message>
        <source>The assessment was not recorded: %1</source>
        <translation>The assessment was not recorded: %1</translation>
    </message>
    <message>
        <source>Assessment recorded: plans for %1 are now checked against it.</source>
        <translation>Assessment recorded: plans for %1 are now checked against it.</translation>
    </message>
    <message>
        <source>Not recorded: measure every direction first (%1 not entered).</source>
        <translation>Not recorded: measure every direction first (%1 not entered).</translation>
    </message>
    <message>
        <source>New patient: %1 stays the patient of the Run screen until the new one is added.</source>
        <translation>New patient: %1 stays the patient of the Run screen until the new one is added.</translation>
    </message>
    <message>
        <source>&amp;New patient</source>
        <translation>&amp;New patient</translation>
    </message>
    <message>
        <source>Cumberland Ankle Instability Tool (CAIT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain and outcomes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain and outcomes cannot be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CAIT recorded for the left ankle: %1/30.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CAIT recorded for the right ankle: %1/30.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The CAIT was not recorded: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The pain stop rule was not set: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain stop rule set: a session stops when pain reaches %1/10.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No pain stop rule: sessions are not stopped by a pain rating.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::PlanChecker</name>
    <message>
        <source>The plan has no exercises yet.</source>
        <translation>The plan has no exercises yet.</translation>
    </message>
</context>
<context>
    <name>talus::ui::PlatformView</name>
    <message>
        <source>&lt;b&gt;3D view unavailable&lt;/b&gt;&lt;br&gt;No X display answers here (DISPLAY is unset or its server is not running), and the 3D renderer needs one.&lt;br&gt;Every pose is still checked below; run the console on a desktop or under Xvfb to see the platform.</source>
        <translation>&lt;b&gt;3D view unavailable&lt;/b&gt;&lt;br&gt;No X display answers here (DISPLAY is unset or its server is not running), and the 3D renderer needs one.&lt;br&gt;Every pose is still checked below; run the console on a desktop or under Xvfb to see the platform.</translation>
    </message>
    <message>
        <source>Camera:</source>
        <translation>Camera:</translation>
    </message>
    <message>
        <source>Front</source>
        <translation>Front</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Side</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Top</translation>
    </message>
    <message>
        <source>Free orbit</source>
        <translation>Free orbit</translation>
    </message>
    <message>
        <source>Show reachable envelope</source>
        <translation>Show reachable envelope</translation>
    </message>
    <message>
        <source>Where the toes can go over every orientation the device can reach</source>
        <translation>Where the toes can go over every orientation the device can reach</translation>
    </message>
    <message>
        <source>leg %1 at %2 % of its stroke</source>
        <translation>leg %1 at %2 % of its stroke</translation>
    </message>
    <message>
        <source>Reachable: %1.</source>
        <translation>Reachable: %1.</translation>
    </message>
    <message>
        <source>No pose</source>
        <translation>No pose</translation>
    </message>
    <message>
        <source>Measured: %1</source>
        <translation>Measured: %1</translation>
    </message>
    <message>
        <source>Not reachable.</source>
        <translation>Not reachable.</translation>
    </message>
    <message>
        <source>Reachable: up to %1 % of the stroke in use</source>
        <translation>Reachable: up to %1 % of the stroke in use</translation>
    </message>
    <message>
        <source>%1 is beyond the patient&apos;s pain-free range (%2: %3).</source>
        <translation>%1 is beyond the patient&apos;s pain-free range (%2: %3).</translation>
    </message>
    <message>
        <source>%1 is beyond the device&apos;s clinical range (%2: %3).</source>
        <translation>%1 is beyond the device&apos;s clinical range (%2: %3).</translation>
    </message>
    <message>
        <source>Too close to a position where the platform loses control of a movement (a singular pose).</source>
        <translation>Too close to a position where the platform loses control of a movement (a singular pose).</translation>
    </message>
    <message>
        <source>Not allowed: the platform can reach it, but validation would refuse it.</source>
        <translation>Not allowed: the platform can reach it, but validation would refuse it.</translation>
    </message>
    <message>
        <source>Measured: not current, the device is not reporting (its last report: %1)</source>
        <translation>Measured: not current, the device is not reporting (its last report: %1)</translation>
    </message>
    <message>
        <source>Measured: unknown, nothing reported since the platform last moved</source>
        <translation>Measured: unknown, nothing reported since the platform last moved</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>medial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lateral</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ankle axis %1 cm off</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::PlaybackBar</name>
    <message>
        <source>Play</source>
        <translation>Play</translation>
    </message>
    <message>
        <source>Drag to move through the session</source>
        <translation>Drag to move through the session</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Playback speed</source>
        <translation>Playback speed</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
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
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Foot strappe&amp;d</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain-free &amp;limits confirmed today</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain &amp;before the run (0-10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not rated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient&apos;s pain now, 0 (none) to 10 (the worst imaginable)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Checklist complete.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start is off: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Answered for the run in progress; the next run asks again.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::RangeProgressChart</name>
    <message>
        <source>date</source>
        <translation>date</translation>
    </message>
    <message>
        <source>%1 over time</source>
        <translation>%1 over time</translation>
    </message>
    <message>
        <source>pain-free %1</source>
        <translation>pain-free %1</translation>
    </message>
    <message>
        <source>reached %1</source>
        <translation>reached %1</translation>
    </message>
    <message>
        <source>degrees (+ %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured on the device</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::ReplayScreen</name>
    <message>
        <source>No run chosen</source>
        <translation>No run chosen</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Runs</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>Events</translation>
    </message>
    <message>
        <source>Export run</source>
        <translation>Export run</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Exported to %1.</source>
        <translation>Exported to %1.</translation>
    </message>
    <message>
        <source>Session report</source>
        <translation>Session report</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Report written to %1.</source>
        <translation>Report written to %1.</translation>
    </message>
    <message>
        <source>The runs cannot be read: %1</source>
        <translation>The runs cannot be read: %1</translation>
    </message>
    <message>
        <source>The patient&apos;s progress cannot be read: %1</source>
        <translation>The patient&apos;s progress cannot be read: %1</translation>
    </message>
    <message>
        <source>No database is open.</source>
        <translation>No database is open.</translation>
    </message>
    <message>
        <source>Run %1 cannot be replayed: %2</source>
        <translation>Run %1 cannot be replayed: %2</translation>
    </message>
    <message>
        <source>Run %1: %2, %3, %4</source>
        <translation>Run %1: %2, %3, %4</translation>
    </message>
    <message>
        <source>%1 samples, %2 measured, %3 long.</source>
        <translation>%1 samples, %2 measured, %3 long.</translation>
    </message>
    <message>
        <source>Choose a run first.</source>
        <translation>Choose a run first.</translation>
    </message>
    <message>
        <source>The run was not exported: %1</source>
        <translation>The run was not exported: %1</translation>
    </message>
    <message>
        <source>&amp;Export run to CSV…</source>
        <translation>&amp;Export run to CSV…</translation>
    </message>
    <message>
        <source>Session &amp;report (PDF)…</source>
        <translation>Session &amp;report (PDF)…</translation>
    </message>
    <message>
        <source>Device &amp;details</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also list what the device layer noted for engineers: the connection, timing, the device&apos;s clock and states.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, run by %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range over time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain and CAIT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a run to see what it planned, reached and hurt.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The run&apos;s patient&apos;s records cannot be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::RequirementsTableModel</name>
    <message>
        <source>Requirement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bound</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Met</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How it was computed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished">unknown</translation>
    </message>
    <message numerus="yes">
        <source>%n out of reach</source>
        <comment>poses of the range</comment>
        <translation>
            <numerusform>%n out of reach</numerusform>
            <numerusform>%n out of reach</numerusform>
        </translation>
    </message>
    <message>
        <source>Reach %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reach the end of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reach every combination of the clinical range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weigh at most %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Carry the foot&apos;s load anywhere on the plate, at every pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the ankle into %1 against its resistance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the ankle near its own axis (not the paper&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>That movement alone, from neutral in %1° steps, for either foot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every combination on a %1° grid, for either foot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sum of the profile&apos;s component masses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown: the profile gives no component masses, and a mass is never estimated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Statics at every pose on a %1° grid, the load straight down at each corner of the plate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Statics from neutral to the end of the range every %1°, the ankle resisting with the paper&apos;s 20 N or its passive stiffness, whichever is larger</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where the platform carries the ankle&apos;s axis at every pose on a %1° grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::RomAssessmentEditor</name>
    <message>
        <source>Dorsiflexion</source>
        <translation>Dorsiflexion</translation>
    </message>
    <message>
        <source>Plantarflexion</source>
        <translation>Plantarflexion</translation>
    </message>
    <message>
        <source>Eversion</source>
        <translation>Eversion</translation>
    </message>
    <message>
        <source>Inversion</source>
        <translation>Inversion</translation>
    </message>
    <message>
        <source>Abduction</source>
        <translation>Abduction</translation>
    </message>
    <message>
        <source>Adduction</source>
        <translation>Adduction</translation>
    </message>
    <message>
        <source>How it was measured, pain reported, ...</source>
        <translation>How it was measured, pain reported, ...</translation>
    </message>
    <message>
        <source>Assessed</source>
        <translation>Assessed</translation>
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
        <translation>Abd / add</translation>
    </message>
    <message>
        <source>Pain-free range, in degrees from neutral:</source>
        <translation>Pain-free range, in degrees from neutral:</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Note</translation>
    </message>
    <message>
        <source>&amp;Record assessment</source>
        <translation>&amp;Record assessment</translation>
    </message>
    <message>
        <source>Source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goniometer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device, jogged at %1°/s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::RunScreen</name>
    <message>
        <source>Ready</source>
        <translation>Ready</translation>
    </message>
    <message>
        <source>Connecting to the device…</source>
        <translation>Connecting to the device…</translation>
    </message>
    <message>
        <source>Homing…</source>
        <translation>Homing…</translation>
    </message>
    <message>
        <source>Moving to the first pose…</source>
        <translation>Moving to the first pose…</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Running</translation>
    </message>
    <message>
        <source>Pausing…</source>
        <translation>Pausing…</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Paused</translation>
    </message>
    <message>
        <source>Resuming…</source>
        <translation>Resuming…</translation>
    </message>
    <message>
        <source>Stopping: returning to neutral…</source>
        <translation>Stopping: returning to neutral…</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>Finished</translation>
    </message>
    <message>
        <source>Homed (%1). Ready to start.</source>
        <translation>Homed (%1). Ready to start.</translation>
    </message>
    <message>
        <source>Homing failed: %1.</source>
        <translation>Homing failed: %1.</translation>
    </message>
    <message>
        <source>Nothing was recorded; no run was started.</source>
        <translation>Nothing was recorded; no run was started.</translation>
    </message>
    <message>
        <source>Not homed</source>
        <translation>Not homed</translation>
    </message>
    <message>
        <source>sim: the simulated platform; serial:PATH: a controller on a serial port</source>
        <translation>sim: the simulated platform; serial:PATH: a controller on a serial port</translation>
    </message>
    <message>
        <source>EMERGENCY STOP
(Space or Esc)</source>
        <translation>EMERGENCY STOP
(Space or Esc)</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Device</translation>
    </message>
    <message>
        <source>The simulated platform</source>
        <translation>The simulated platform</translation>
    </message>
    <message>
        <source>Patient: %1 %2</source>
        <translation>Patient: %1 %2</translation>
    </message>
    <message>
        <source>Patient: none chosen (choose one on the Patients screen)</source>
        <translation>Patient: none chosen (choose one on the Patients screen)</translation>
    </message>
    <message>
        <source>Plan: %1, %2 exercises, %3</source>
        <translation>Plan: %1, %2 exercises, %3</translation>
    </message>
    <message>
        <source>Plan: none (compose one and press &quot;Use this plan for the run&quot;)</source>
        <translation>Plan: none (compose one and press &quot;Use this plan for the run&quot;)</translation>
    </message>
    <message>
        <source>Choose a patient and a plan first.</source>
        <translation>Choose a patient and a plan first.</translation>
    </message>
    <message>
        <source>Nothing moved and nothing was recorded.</source>
        <translation>Nothing moved and nothing was recorded.</translation>
    </message>
    <message>
        <source>Time left: 0:00</source>
        <translation>Time left: 0:00</translation>
    </message>
    <message>
        <source>Completed</source>
        <translation>Completed</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Stopped</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>EMERGENCY STOP</translation>
    </message>
    <message>
        <source>DEVICE FAULT</source>
        <translation>DEVICE FAULT</translation>
    </message>
    <message>
        <source>Exercise %1 of %2: %3</source>
        <translation>Exercise %1 of %2: %3</translation>
    </message>
    <message>
        <source>Repetition %1 of %2</source>
        <translation>Repetition %1 of %2</translation>
    </message>
    <message>
        <source>Between repetitions</source>
        <translation>Between repetitions</translation>
    </message>
    <message>
        <source>Time left: %1</source>
        <translation>Time left: %1</translation>
    </message>
    <message>
        <source>Home and Start are off; plans can still be composed.</source>
        <translation>Home and Start are off; plans can still be composed.</translation>
    </message>
    <message>
        <source>Blocked</source>
        <translation>Blocked</translation>
    </message>
    <message>
        <source>No database is open: the run could not be logged, so it does not start.</source>
        <translation>No database is open: the run could not be logged, so it does not start.</translation>
    </message>
    <message>
        <source>Acknowledged: Home or Start when the patient is ready.</source>
        <translation>Acknowledged: Home or Start when the patient is ready.</translation>
    </message>
    <message>
        <source>actuator %1 home</source>
        <translation>actuator %1 home</translation>
    </message>
    <message>
        <source>actuator %1 %2 % (%3 mm to go)</source>
        <translation>actuator %1 %2 % (%3 mm to go)</translation>
    </message>
    <message>
        <source>Homing: %1</source>
        <translation>Homing: %1</translation>
    </message>
    <message>
        <source>out of the platform&apos;s reach</source>
        <translation>out of the platform&apos;s reach</translation>
    </message>
    <message>
        <source>too close to a position where the platform loses control of a movement</source>
        <translation>too close to a position where the platform loses control of a movement</translation>
    </message>
    <message>
        <source>outside the clinical range</source>
        <translation>outside the clinical range</translation>
    </message>
    <message>
        <source>No plan can run with the device profile %1: every plan starts and ends at neutral, and neutral is %2.</source>
        <translation>No plan can run with the device profile %1: every plan starts and ends at neutral, and neutral is %2.</translation>
    </message>
    <message>
        <source>Choose another device profile in Settings; plans can still be composed.</source>
        <translation>Choose another device profile in Settings; plans can still be composed.</translation>
    </message>
    <message>
        <source>Device profile %1 in use: Start homes the device with it first.</source>
        <translation>Device profile %1 in use: Start homes the device with it first.</translation>
    </message>
    <message>
        <source>%1 The first: %2</source>
        <translation>%1 The first: %2</translation>
    </message>
    <message>
        <source>&amp;Find ports</source>
        <translation>&amp;Find ports</translation>
    </message>
    <message>
        <source>&amp;Home</source>
        <translation>&amp;Home</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;Start</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation>&amp;Resume</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>S&amp;top</translation>
    </message>
    <message>
        <source>F&amp;oot on the platform</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation type="unfinished">Choose…</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Say which foot is strapped to the platform: the plan is mirrored for it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not the injured side recorded for this patient; the run&apos;s events will say so.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The plan is mirrored for this foot and checked again before anything moves.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Confirm which foot is on the platform first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The run ended before the plan&apos;s end; the bar shows how far it got.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not connected: Home or Start connects to the device first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The composer&apos;s &quot;%1&quot; has changes this run does not include. To run them, press &quot;Use this plan for the run&quot; in the composer (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jogging: hold a direction to move</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a patient first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog at %1°/s: hold a direction to move the foot, let go to hold.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Moving</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Holding</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database does not take this run&apos;s log now: %1 rows wait. The run stops safely.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The run&apos;s log is behind: %1 rows wait for the database.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing is lost: the rows wait in memory, copied to a recovery file on this computer as they wait, and arrive if the database takes them again; what it still refuses when the run is closed stays in that file, which Settings offers to import.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The device did not confirm that it stopped: use the platform&apos;s hardware emergency stop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device halted: a device fault, not yet acknowledged.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device halted: an emergency stop, not yet acknowledged.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::RunSummaryModel</name>
    <message>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pain-free limit at the time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (measured)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (commanded)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not assessed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::RunTableModel</name>
    <message>
        <source>Started</source>
        <translation>Started</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Outcome</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Samples</translation>
    </message>
    <message>
        <source>Run by</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::SessionTimeline</name>
    <message>
        <source>Session timeline</source>
        <translation>Session timeline</translation>
    </message>
    <message>
        <source>No exercises yet</source>
        <translation>No exercises yet</translation>
    </message>
    <message>
        <source>every pose valid</source>
        <translation>every pose valid</translation>
    </message>
    <message numerus="yes">
        <source>%n invalid stretch(es)</source>
        <translation>
            <numerusform>%n invalid stretch(es)</numerusform>
            <numerusform>%n invalid stretch(es)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>talus::ui::SettingsScreen</name>
    <message>
        <source>Where the database is</source>
        <translation>Where the database is</translation>
    </message>
    <message>
        <source>SQLite databases (*.sqlite *.db)</source>
        <translation>SQLite databases (*.sqlite *.db)</translation>
    </message>
    <message>
        <source>Built-in: default device</source>
        <translation>Built-in: default device</translation>
    </message>
    <message>
        <source>Built-in: the paper&apos;s geometry</source>
        <translation>Built-in: the paper&apos;s geometry</translation>
    </message>
    <message>
        <source>From a file</source>
        <translation>From a file</translation>
    </message>
    <message>
        <source>Device profile file (.json)</source>
        <translation>Device profile file (.json)</translation>
    </message>
    <message>
        <source>Device profile</source>
        <translation>Device profile</translation>
    </message>
    <message>
        <source>Device profiles (*.json)</source>
        <translation>Device profiles (*.json)</translation>
    </message>
    <message>
        <source>Choose where the database is.</source>
        <translation>Choose where the database is.</translation>
    </message>
    <message>
        <source>The database path %1 is a folder, not a file.</source>
        <translation>The database path %1 is a folder, not a file.</translation>
    </message>
    <message>
        <source>The database folder %1 is a file.</source>
        <translation>The database folder %1 is a file.</translation>
    </message>
    <message>
        <source>The database folder %1 cannot be written to.</source>
        <translation>The database folder %1 cannot be written to.</translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation>Not applied: %1</translation>
    </message>
    <message>
        <source>Not applied: the device profile cannot be used: %1</source>
        <translation>Not applied: the device profile cannot be used: %1</translation>
    </message>
    <message>
        <source>Applied. Device profile “%1”.</source>
        <translation>Applied. Device profile “%1”.</translation>
    </message>
    <message>
        <source>The language was changed.</source>
        <translation>The language was changed.</translation>
    </message>
    <message>
        <source>&amp;Apply</source>
        <translation>&amp;Apply</translation>
    </message>
    <message>
        <source>&amp;Database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device &amp;profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loc&amp;k after idle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Choose…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ch&amp;oose…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>never</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With user accounts, the console locks after this long without use (0: never).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An SQLite file on this computer, or a clinic&apos;s PostgreSQL server: postgresql://user@host/clinic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database address %1 cannot be used: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database address %1 holds a password, which would be saved in the console&apos;s settings: keep it in ~/.pgpass (or PGPASSWORD) instead.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::SpeedControl</name>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slower</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faster</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The plan&apos;s path at a fraction of its speed, from %1 % to %2 %: never faster than the plan was checked for.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 % slower</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 % faster</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::UserTableModel</name>
    <message>
        <source>admin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Role</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Since</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Failed logins</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>may log in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>disabled since %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Access</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::ViewScreen</name>
    <message>
        <source>No plan loaded: set the pose by hand, or open a plan to play it back.</source>
        <translation>No plan loaded: set the pose by hand, or open a plan to play it back.</translation>
    </message>
    <message>
        <source>Open a session plan</source>
        <translation>Open a session plan</translation>
    </message>
    <message>
        <source>Session plans (*.json);;All files (*)</source>
        <translation>Session plans (*.json);;All files (*)</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Pose</translation>
    </message>
    <message>
        <source>Positive: %1. Negative: %2.</source>
        <translation>Positive: %1. Negative: %2.</translation>
    </message>
    <message>
        <source>Positive values: dorsiflexion, eversion, abduction.</source>
        <translation>Positive values: dorsiflexion, eversion, abduction.</translation>
    </message>
    <message>
        <source>%1 · %2 long</source>
        <translation>%1 · %2 long</translation>
    </message>
    <message>
        <source>Could not open %1: %2</source>
        <translation>Could not open %1: %2</translation>
    </message>
    <message>
        <source>&amp;Open plan…</source>
        <translation>&amp;Open plan…</translation>
    </message>
    <message>
        <source>&amp;Neutral</source>
        <translation>&amp;Neutral</translation>
    </message>
</context>
<context>
    <name>talus::ui::ViolinChart</name>
    <message>
        <source>Reachable orientations per movement</source>
        <translation>Reachable orientations per movement</translation>
    </message>
    <message>
        <source>Angle (degrees)</source>
        <translation>Angle (degrees)</translation>
    </message>
    <message>
        <source>Reachable workspace</source>
        <translation>Reachable workspace</translation>
    </message>
    <message>
        <source>Clinical range</source>
        <translation>Clinical range</translation>
    </message>
    <message>
        <source>Quartiles</source>
        <translation>Quartiles</translation>
    </message>
    <message>
        <source>Median</source>
        <translation>Median</translation>
    </message>
</context>
<context>
    <name>talus::ui::WaitingRunLogModel</name>
    <message>
        <source>Cannot be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Its run is playing now: import it once the run has ended</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run %1 is not in this database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready to import</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run</source>
        <translation type="unfinished">Run</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation type="unfinished">Patient</translation>
    </message>
    <message>
        <source>Saved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::WaitingRunLogsPanel</name>
    <message>
        <source>Run logs waiting outside the database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import into their runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The selected logs, or all of them when none is selected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Look a&amp;gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No run log waits: every run&apos;s rows are in the database.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n run log(s) could not be written to the database during their runs and were saved on this computer instead. Import them to make them part of their runs (replay, reports, progress).</source>
        <translation>
            <numerusform>%n run log could not be written to the database during its run and was saved on this computer instead. Import it to make it part of its run (replay, reports, progress).</numerusform>
            <numerusform>%n run logs could not be written to the database during their runs and were saved on this computer instead. Import them to make them part of their runs (replay, reports, progress).</numerusform>
        </translation>
    </message>
    <message>
        <source>Not imported: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run %1: %2 samples, %3 measurements and %4 events added.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not imported now: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(%1 samples, %2 measurements and %3 events of its file were in the database already.)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>talus::ui::WorkspaceScreen</name>
    <message>
        <source>none found within ±90°</source>
        <translation>none found within ±90°</translation>
    </message>
    <message>
        <source>inside the clinical range</source>
        <translation>inside the clinical range</translation>
    </message>
    <message>
        <source>%1° beyond the clinical range</source>
        <translation>%1° beyond the clinical range</translation>
    </message>
    <message>
        <source>&lt;b&gt;The device reaches the whole clinical range&lt;/b&gt; (%1 combined poses checked at %2° steps); the tightest leg keeps %3 mm of stroke, at %4.</source>
        <translation>&lt;b&gt;The device reaches the whole clinical range&lt;/b&gt; (%1 combined poses checked at %2° steps); the tightest leg keeps %3 mm of stroke, at %4.</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#b3261e&apos;&gt;The device does not reach the whole clinical range&lt;/b&gt;: %1 of %2 combined poses are out of reach.</source>
        <translation>&lt;b style=&apos;color:#b3261e&apos;&gt;The device does not reach the whole clinical range&lt;/b&gt;: %1 of %2 combined poses are out of reach.</translation>
    </message>
    <message>
        <source>For example %1: %2</source>
        <translation>For example %1: %2</translation>
    </message>
    <message>
        <source>&lt;b&gt;Singularity margin.&lt;/b&gt; Worst conditioning inside the clinical range: %1 (at %2). Nearest ill-conditioned pose (condition above %3): %4. Nearest singular pose: %5.</source>
        <translation>&lt;b&gt;Singularity margin.&lt;/b&gt; Worst conditioning inside the clinical range: %1 (at %2). Nearest ill-conditioned pose (condition above %3): %4. Nearest singular pose: %5.</translation>
    </message>
    <message>
        <source>From neutral, 1° of abduction changes a leg by %1 mm%2.</source>
        <translation>From neutral, 1° of abduction changes a leg by %1 mm%2.</translation>
    </message>
    <message>
        <source>: the device can hardly drive or sense abduction there</source>
        <translation>: the device can hardly drive or sense abduction there</translation>
    </message>
    <message>
        <source>%1: reachable %2, clinical %3%4</source>
        <translation>%1: reachable %2, clinical %3%4</translation>
    </message>
    <message>
        <source> (not all reachable)</source>
        <translation> (not all reachable)</translation>
    </message>
    <message>
        <source>Quick (61 per axis)</source>
        <translation>Quick (61 per axis)</translation>
    </message>
    <message>
        <source>As the paper (150 per axis)</source>
        <translation>As the paper (150 per axis)</translation>
    </message>
    <message>
        <source>Workspace of the device profile “%1”</source>
        <translation>Workspace of the device profile “%1”</translation>
    </message>
    <message>
        <source>Computing the workspace of “%1”…</source>
        <translation>Computing the workspace of “%1”…</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#b3261e&apos;&gt;The workspace could not be computed:&lt;/b&gt; %1</source>
        <translation>&lt;b style=&apos;color:#b3261e&apos;&gt;The workspace could not be computed:&lt;/b&gt; %1</translation>
    </message>
    <message>
        <source>%1 of %2 orientations on a %3-per-axis grid over ±90° are reachable (%4 %).</source>
        <translation>%1 of %2 orientations on a %3-per-axis grid over ±90° are reachable (%4 %).</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>For a left foot: the movements and the clinical range are the left foot&apos;s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>For a right foot: the movements and the clinical range are the right foot&apos;s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Resolution:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Foot:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>actuators&apos; rating</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angle of the movement (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>force (N)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hardest-working actuator, %1 N on the foot plate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hardest-working actuator under the foot&apos;s load</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>For each movement held at an angle, the largest force any actuator needs over the rest of the clinical range with the paper&apos;s support load straight down anywhere on the foot plate.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
