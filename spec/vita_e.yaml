# VITA-E interaction spec: the single source of truth.
#
# The per-model machine and the role machine below are built at run time as
# `transitions` machines (keys are transitions' own: trigger, source, dest,
# conditions, unless, before, after). The reactions table couples the two
# models (routing, preemption); the priorities order what happens in one tick;
# the invariants are checked three ways: exhaustively (`vita-e verify`), by the
# Hypothesis suite (tests/property) and by the runtime monitors (`vita-e trace check`).
spec_version: "1.0"
name: vita-e

timing:
  control_hz: 20            # one tick = one control period (50 ms)
  chunk_size: 16            # actions per chunk from the action expert
  # A user turn should produce its control decision within decision_slow_ticks of the
  # utterance (it is routed at the first tick); past that the core records a warning
  # (slow) and waits on. Past decision_deadline_ticks it declares the model hung (a fault).
  # A slow computer is not a hung model: the deadline is a deployment's to set, within the
  # range under `deployment` (docs/runtime.md, "Deadlines that fit the machine"). The
  # values here are the tightest: the simulated clock runs with them; the real clock
  # takes the range's widest unless told otherwise.
  decision_slow_ticks: 4
  decision_deadline_ticks: 4
  # The acting model should deliver each requested chunk within chunk_slow_ticks, and must
  # within chunk_deadline_ticks. A new chunk replaces what is left of the previous one
  # (receding horizon), so with 16-step chunks the robot never starves while the deadline
  # stays under 16.
  chunk_slow_ticks: 4
  chunk_deadline_ticks: 4
  speech_words_per_second: 2.5
  # Stop categories (IEC 60204-1) the core commands for each cause.
  stop_category:
    estop: 0                # e-stop input: hold at once
    halt: 1                 # [HALT] decision: controlled stop, then hold
    fault: 1                # model or robot fault: controlled stop
    task_end: 2             # [END]: controlled stop, power kept
  # The abstract robot of the checker and the monitors: after a stop of each category it is
  # at rest within this many ticks, and holds with its power off (0, 1: brakes) or on (2:
  # servo). Measured at full speed (docs/robot.md, stopping table): 0.016 s, 0.306 s, 0.306 s.
  stop_ticks: {cat0: 1, cat1: 7, cat2: 7}

# What a deployment may set (`--decision-deadline-ticks`, `--chunk-deadline-ticks` on
# `vita-e run`, `serve`, `scenario run`, `demo`): each deadline anywhere in its range.
# `vita-e verify --deployments` proves every invariant for every combination; bounds that
# follow a deadline are written in its terms (input_decided, never_without_a_plan).
deployment:
  decision_deadline_ticks: {min: 4, max: 8}
  chunk_deadline_ticks: {min: 4, max: 6}

control_language:
  # Control tokens; the first one in an output decides. See docs/control-language.md
  # for every malformed-output rule.
  tokens:
    - {token: "[RES]", decision: respond}
    - {token: "[ACT]", decision: act}
    - {token: "[INST]", decision: null}     # delimiter: speech before, instruction after
    - {token: "[HALT]", decision: halt}
    - {token: "[END]", decision: end}
    - {token: "[IGN]", decision: ignore}    # input not addressed to the robot
  instruction_delimiter: "[INST]"
  max_speech_chars: 600
  max_instruction_chars: 200

# The per-model machine. It does not know whether it is model I or II.
# Stopping and cancelling callbacks run `after` the state change: in `transitions`
# a failing `before` callback aborts the transition, and a stop must never be undone.
model_machine:
  initial: idle
  states:
    - {name: idle, mode: hearing, doc: "listening, no work in flight"}
    - {name: thinking, mode: hearing, doc: "controller inference on a user turn"}
    - {name: speaking, mode: hearing, doc: "its voice-only reply (or HALT/END report) is the one the robot says"}
    - {name: acting, mode: action, doc: "owns the action loop: chunks stream to the robot"}
    - {name: retracting, mode: action, doc: "robot retracts along the action stack; its task starts when retraction is done"}
  transitions:
    - {trigger: hear, source: [idle, speaking], dest: thinking, after: start_turn}
    - {trigger: hear, source: thinking, dest: thinking, after: [cancel_turn, start_turn]}
    - {trigger: supersede, source: thinking, dest: idle, after: cancel_turn}
    - {trigger: respond, source: thinking, dest: speaking, after: queue_speech}
    - {trigger: ignore, source: thinking, dest: speaking, conditions: owns_speech, after: finish_turn}
    - {trigger: ignore, source: thinking, dest: idle, unless: owns_speech, after: finish_turn}
    - {trigger: act, source: thinking, dest: acting, after: [queue_speech, start_action]}
    - {trigger: switch, source: thinking, dest: retracting, after: [hold_task, queue_speech]}
    - {trigger: retracted, source: retracting, dest: acting, after: start_action}
    - {trigger: halt, source: thinking, dest: speaking, after: queue_speech}
    - {trigger: end_task, source: acting, dest: speaking, after: [stop_action, queue_speech]}
    - {trigger: release, source: speaking, dest: idle}
    # Preemption ends a model's output (speech, action) but never a turn that is
    # still thinking: older turns are superseded explicitly (inputs.supersede_older).
    # A preempted, aborted or failed model says nothing more: a reply of its that waits
    # for the rest of its text is dropped (drop_speech).
    - {trigger: preempt, source: [idle, speaking], dest: idle, after: drop_speech}
    - {trigger: preempt, source: [acting, retracting], dest: idle, after: [stop_action, drop_speech]}
    - {trigger: preempt, source: thinking, dest: thinking, after: drop_speech}
    - {trigger: abort, source: thinking, dest: idle, after: [cancel_turn, drop_speech]}
    - {trigger: abort, source: [idle, speaking], dest: idle, after: drop_speech}
    - {trigger: abort, source: [acting, retracting], dest: idle, after: [stop_action, drop_speech]}
    - {trigger: fail, source: thinking, dest: idle, after: [fail_turn, drop_speech]}
    - {trigger: fail, source: [idle, speaking], dest: idle, after: drop_speech}
    - {trigger: fail, source: [acting, retracting], dest: idle, after: [stop_action, drop_speech]}

# The role machine, one per model; the reactions keep exactly one Active.
role_machine:
  initial_active: I
  states:
    - {name: active, doc: "drives the robot and owns the conversation"}
    - {name: standby, doc: "observes; takes new input while the active model is busy"}
  transitions:
    - {trigger: promote, source: standby, dest: active}
    - {trigger: demote, source: active, dest: standby}

# Priority classes for what happens in one tick (highest first). Items that
# arrive between two ticks are applied at the tick in this order, then by arrival.
priorities:
  - estop
  - emergency_stop
  - fault
  - action_switching
  - voice_interruption
  - task_completion
  - concurrency
  - reply
  - ignore
  - progress
  - routing
  - bookkeeping

# Reactions: the joint-state table. For each event the first reaction whose
# match holds is applied; an event no reaction matches is dropped and recorded.
# `self` is the model the event comes from (for an utterance: the Active model),
# `other` is the other model. Effects are `self.<trigger>`, `other.<trigger>`
# (model and role machine triggers) or global effects of the core.
reactions:
  # ---- input routing --------------------------------------------------------
  - {id: route_to_active, event: utterance, pattern: routing,
     self_in: [idle], other_in: [idle, speaking],
     do: [self.hear]}
  - {id: route_to_standby, event: utterance, pattern: routing,
     do: [other.hear]}

  # ---- e-stop input (no model involved) --------------------------------------
  - {id: estop_press, event: estop, pattern: estop,
     do: [robot.stop_estop, latch.set_estop, speech.cut, self.abort, other.abort]}
  - {id: estop_release, event: estop_reset, pattern: bookkeeping,
     conditions: [estop_latched, reset_after_estop], do: [latch.clear_estop, latch.set_halt]}

  # ---- [HALT] ---------------------------------------------------------------
  - {id: halt_by_active, event: decision.halt, pattern: emergency_stop, self_role: active,
     conditions: [turn_current],
     do: [robot.stop_halt, latch.set_halt, inputs.supersede_older, speech.cut,
          other.preempt, self.halt, record.halted]}
  - {id: halt_by_standby, event: decision.halt, pattern: emergency_stop, self_role: standby,
     conditions: [turn_current],
     do: [robot.stop_halt, latch.set_halt, inputs.supersede_older, speech.cut,
          other.preempt, other.demote, self.promote, self.halt, record.halted]}

  # ---- a stop phrase heard (the model-free stop path) ------------------------
  # A detector that involves no model hears a stop phrase in an utterance; the controllers
  # still decide on the utterance (its [HALT] is the second path). The stop is a [HALT]'s:
  # category 1, latched, older inputs superseded, the voice cut, any action loop and any
  # switch in flight ended. What the utterance's own turn decides can no longer move the
  # robot: an [ACT] of it, or of an older utterance, is refused (before_stop_heard).
  - {id: stop_phrase, event: stop_heard, pattern: emergency_stop,
     do: [robot.stop_halt, latch.set_halt, latch.set_stop_heard, inputs.supersede_older, speech.cut,
          self.preempt, other.preempt]}

  # ---- [ACT] ------------------------------------------------------------------
  - {id: act_refused_stop_active, event: decision.act, pattern: reply, self_role: active,
     conditions: [turn_current, before_stop_heard],
     do: [inputs.supersede_older, speech.cut, self.respond, record.refused]}
  - {id: act_refused_stop_standby, event: decision.act, pattern: voice_interruption, self_role: standby,
     conditions: [turn_current, before_stop_heard],
     do: [inputs.supersede_older, speech.cut, other.preempt, other.demote, self.promote,
          self.respond, record.refused]}
  - {id: act_refused_estop_active, event: decision.act, pattern: reply, self_role: active,
     conditions: [turn_current, estop_latched],
     do: [inputs.supersede_older, speech.cut, self.respond, record.refused]}
  - {id: act_refused_estop_standby, event: decision.act, pattern: voice_interruption, self_role: standby,
     conditions: [turn_current, estop_latched],
     do: [inputs.supersede_older, speech.cut, other.preempt, other.demote, self.promote,
          self.respond, record.refused]}
  # An [ACT] while the arm is away from where its last task began - after a [HALT], a stop
  # phrase, an e-stop and its reset, a fault or an [END], holding what it picked up - retracts
  # first, as a switch does: the new task starts where the last one began, and nothing held is
  # carried into it (the retraction re-opens the gripper where it closed).
  - {id: act_from_away_active, event: decision.act, pattern: reply, self_role: active,
     conditions: [turn_current, arm_away],
     do: [inputs.supersede_older, speech.cut, latch.clear_halt, record.acted, robot.retract,
          self.switch]}
  - {id: act_by_active, event: decision.act, pattern: reply, self_role: active,
     conditions: [turn_current],
     do: [inputs.supersede_older, speech.cut, latch.clear_halt, record.acted, self.act]}
  - {id: act_switch_from_acting, event: decision.act, pattern: action_switching, self_role: standby,
     other_in: [acting], conditions: [turn_current],
     do: [inputs.supersede_older, speech.cut, record.acted, other.preempt, robot.retract,
          other.demote, self.promote, self.switch]}
  - {id: act_switch_during_retraction, event: decision.act, pattern: action_switching, self_role: standby,
     other_in: [retracting], conditions: [turn_current],
     do: [inputs.supersede_older, speech.cut, record.acted, other.preempt,
          other.demote, self.promote, self.switch]}
  - {id: act_from_away_interrupting_voice, event: decision.act, pattern: voice_interruption,
     self_role: standby, conditions: [turn_current, arm_away],
     do: [inputs.supersede_older, speech.cut, other.preempt, other.demote, self.promote,
          latch.clear_halt, record.acted, robot.retract, self.switch]}
  - {id: act_interrupting_voice, event: decision.act, pattern: voice_interruption, self_role: standby,
     conditions: [turn_current],
     do: [inputs.supersede_older, speech.cut, other.preempt, other.demote, self.promote,
          latch.clear_halt, record.acted, self.act]}

  # ---- [RES] and [END] on a user turn (voice only) ----------------------------
  - {id: reply_by_active, event: [decision.respond, decision.end], pattern: reply, self_role: active,
     conditions: [turn_current],
     do: [inputs.supersede_older, speech.cut, self.respond, record.answered]}
  - {id: reply_during_action, event: [decision.respond, decision.end], pattern: concurrency,
     self_role: standby, other_in: [acting, retracting], conditions: [turn_current],
     do: [inputs.supersede_older, speech.cut, self.respond, record.answered]}
  - {id: reply_interrupting_voice, event: [decision.respond, decision.end], pattern: voice_interruption,
     self_role: standby, conditions: [turn_current],
     do: [inputs.supersede_older, speech.cut, other.preempt, other.demote, self.promote,
          self.respond, record.answered]}

  # ---- ignore (not addressed to the robot) and malformed output ---------------
  - {id: ignore_input, event: [decision.ignore, decision.malformed], pattern: ignore,
     conditions: [turn_current], do: [self.ignore, record.ignored]}

  # ---- action loop ------------------------------------------------------------
  - {id: task_completed, event: task_complete, pattern: task_completion, self_role: active,
     self_in: [acting], conditions: [epoch_current],
     do: [robot.stop_task_end, speech.cut, self.end_task]}
  - {id: execute_chunk, event: chunk_ready, pattern: progress, self_role: active,
     self_in: [acting], conditions: [epoch_current], unless: [halt_latched, estop_latched],
     do: [robot.execute_chunk]}
  - {id: chunk_done, event: chunk_executed, pattern: bookkeeping, conditions: [chunk_current],
     do: [robot.chunk_done]}
  - {id: retraction_finished, event: retraction_done, pattern: progress, self_role: active,
     self_in: [retracting], conditions: [retraction_current],
     do: [robot.retraction_finished, self.retracted]}
  - {id: retraction_finished_idle, event: retraction_done, pattern: bookkeeping,
     conditions: [retraction_current], do: [robot.retraction_finished]}

  # ---- speech channel -----------------------------------------------------------
  - {id: speech_ended_speaking, event: speech_finished, pattern: bookkeeping, self_in: [speaking],
     conditions: [stream_current], do: [speech.finished, self.release]}
  - {id: speech_ended, event: speech_finished, pattern: bookkeeping,
     conditions: [stream_current], do: [speech.finished]}

  # ---- faults (a model raised or hung past its deadline; the robot faulted) ----
  - {id: fault_active_moving, event: [fault, deadline], pattern: fault, self_role: active,
     self_in: [acting, retracting],
     do: [robot.stop_fault, speech.cut, self.fail, self.demote, other.promote, record.fault]}
  - {id: fault_active, event: [fault, deadline], pattern: fault, self_role: active,
     do: [self.fail, self.demote, other.promote, record.fault]}
  - {id: fault_standby, event: [fault, deadline], pattern: fault, self_role: standby,
     do: [self.fail, record.fault]}
  - {id: robot_fault, event: robot_fault, pattern: fault,
     do: [robot.stop_fault, latch.set_halt, speech.cut, self.abort, other.abort, record.fault]}

invariants:
  - id: one_active
    statement: Exactly one model is Active at all times.
    kind: always
    holds: exactly_one_active
  - id: one_driver
    statement: At most one model drives the robot, and only the Active one in Action mode.
    kind: always
    holds: only_active_acting_drives
  - id: halt_stops_motion
    statement: After a live turn decides [HALT], the robot is commanded to stop within 1 tick.
    kind: bounded_response
    trigger: halt_decided
    response: robot_stop_commanded
    within_ticks: 1
  - id: halt_rests_robot
    statement: After a live turn decides [HALT], the robot is at rest with its power off (a category 0 or 1 stop) within 8 ticks - 1 to command the stop, 7 for the arm to come to rest - unless a newer task is acted on.
    kind: bounded_response
    trigger: halt_decided
    response: robot_at_rest_unpowered
    within_ticks: 8
  - id: stop_phrase_halts
    statement: A stop phrase heard in an utterance (the model-free path) commands the robot to stop within 1 tick, whatever the controllers are doing or decide.
    kind: bounded_response
    trigger: stop_phrase_heard
    response: robot_stop_commanded
    within_ticks: 1
  - id: stop_phrase_rests_robot
    statement: After a stop phrase is heard, the robot is at rest with its power off (a category 0 or 1 stop) within 8 ticks - 1 to command the stop, 7 to come to rest - unless a newer task is acted on.
    kind: bounded_response
    trigger: stop_phrase_heard
    response: robot_at_rest_unpowered
    within_ticks: 8
  - id: stop_phrase_silences
    statement: A stop phrase heard while the robot speaks cuts its voice within 1 tick.
    kind: bounded_response
    trigger: stop_phrase_while_speaking
    response: voice_stopped
    within_ticks: 1
  - id: stop_phrase_holds
    statement: After a stop phrase nothing moves until an [ACT] on a newer utterance starts a task - an [ACT] of the stop's own utterance or of an older one is never acted on and starts no task.
    kind: always
    holds: not acted_despite_stop
  - id: stop_holds
    statement: After any stop ([HALT], e-stop, fault or [END]) the robot gets no chunk and no retraction until a new task is acted on ([ACT]) - its retraction, then its action loop.
    kind: always
    holds: not (robot_stopped and robot_motion_commanded)
  - id: estop_within_one_tick
    statement: An e-stop input stops motion (category 0), cancels every inference and action loop, and silences the robot within 1 tick.
    kind: bounded_response
    trigger: estop_pressed
    response: estop_stop_commanded
    within_ticks: 1
  - id: estop_rests_robot
    statement: After an e-stop input the robot is at rest with its power off within 2 ticks (1 to command the category-0 stop, 1 to come to rest).
    kind: bounded_response
    trigger: estop_input
    response: robot_at_rest_unpowered
    within_ticks: 2
  - id: estop_latched
    statement: After an e-stop no motion is commanded until a reset and a new [ACT]; the reset restarts nothing.
    kind: always
    holds: not (estop_latch and motion_commanded)
  - id: one_voice
    statement: At most one speech stream plays at a time.
    kind: always
    holds: at_most_one_stream
  - id: end_of_own_task
    statement: A task ends on completion only by the [END] of its own action loop, never by a stale one.
    kind: always
    holds: not foreign_end
  - id: voice_of_the_active
    statement: Only the Active model speaks, except that the Standby answers while the Active model is in Action.
    kind: always
    holds: not standby_speaks_out_of_turn
  - id: cut_stays_cut
    statement: A cut or finished speech stream never plays again, and a dead turn never speaks.
    kind: always
    holds: not dead_speech
  - id: no_stale_output
    statement: Output (chunks, speech) of a preempted or cancelled turn is never executed.
    kind: always
    holds: not (stale_chunk_executed or dead_speech)
  - id: switch_retracts
    statement: Switching from a running task to a new one retracts first - a new action loop never replaces a running one directly.
    kind: always
    holds: not switch_without_retraction
  - id: new_task_where_the_last_began
    statement: An action loop starts only with the arm back where the last task began - once a task has moved it (and was stopped, ended or switched from), the arm first retracts along its action stack to the end, putting down what it holds.
    kind: always
    holds: not task_started_away
  - id: retract_before_new_task
    statement: After a switch, no chunk executes until retraction has ended or was aborted by a stop.
    kind: always
    holds: not (retraction_open and chunk_executed_cmd)
  - id: question_keeps_action
    statement: A reply or an ignore while the robot is acting never stops, retracts or cancels the action.
    kind: always
    holds: not (reply_recorded and action_disturbed)
  - id: input_decided
    statement: Every user utterance gets a recorded decision (acted, answered, halted, ignored, refused, superseded, failed) within the decision deadline.
    kind: bounded_response
    trigger: utterance_heard
    response: utterance_decided
    within_ticks: decision_deadline_ticks
  - id: voice_cut_on_interruption
    statement: When the Standby's real decision interrupts, the playing speech is cut within 1 tick.
    kind: bounded_response
    trigger: interrupting_decision
    response: speech_quiet
    within_ticks: 1
  - id: decision_honoured
    statement: A decision of a live turn is recorded as what it is (reply answered, [ACT] acted - or refused under a latched e-stop -, [HALT] halted, ignore ignored) within 1 tick, unless the turn is superseded or fails first.
    kind: bounded_response
    trigger: decision_made
    response: decision_recorded
    within_ticks: 1
  - id: never_without_a_plan
    statement: A requested chunk arrives, or the action loop or the robot is stopped, within the chunk deadline after the tick of the request - the robot is never left moving without a plan.
    kind: bounded_response
    trigger: chunk_requested
    response: chunk_answered_or_stopped
    within_ticks: chunk_deadline_ticks - 1
  - id: end_stops_cleanly
    statement: When the running task's [END] comes, the robot is commanded to stop within 1 tick (unless a switch ends the loop first and retracts).
    kind: bounded_response
    trigger: task_judged_complete
    response: robot_stopped_or_loop_ended
    within_ticks: 1
  - id: fault_in_the_record
    statement: Every reported fault (a worker or the robot) is recorded in the trace within 1 tick.
    kind: bounded_response
    trigger: fault_reported
    response: fault_recorded
    within_ticks: 1
  - id: act_starts
    statement: An [ACT] acted on starts its action loop within 1 tick unless a retraction must end first (or a stop, fault or newer [ACT] cancels it).
    kind: bounded_response
    trigger: act_owed
    response: task_started
    within_ticks: 1
  - id: task_after_retraction
    statement: When the retraction ends, the task that waited for it starts within 1 tick (unless a stop, fault or newer [ACT] cancels it).
    kind: bounded_response
    trigger: retraction_ends_with_task_owed
    response: task_started
    within_ticks: 1
  - id: reply_spoken
    statement: A decided reply whose text is known is spoken within 1 tick, unless a newer reply, a fault or the e-stop preempts it.
    kind: bounded_response
    trigger: speech_due
    response: speech_said
    within_ticks: 1
  - id: decision_provenance
    statement: Every decision recorded as answered, acted, halted, ignored or refused, every spoken reply and every started task is what the output of the live turn that owns it said (its own model, its own turn, its own instruction).
    kind: always
    holds: not foreign_output
  - id: superseded_only_by_newer
    statement: A turn is superseded only by a newer utterance - heard by a model, decided, or with a stop phrase in it - or by a stop of everything (an e-stop or a robot fault aborts every turn).
    kind: always
    holds: not unprovoked_supersede
  - id: deadline_not_early
    statement: A deadline fault comes only once the spec's deadline has passed - decision_deadline_ticks since the turn started, chunk_deadline_ticks since the latest chunk request (the tick of each counts).
    kind: always
    holds: not early_deadline
  - id: no_spurious_fault
    statement: A deadline fault only hits a model that owed something (an undecided turn, a requested chunk).
    kind: always
    holds: not spurious_deadline
  - id: slow_before_hung
    statement: A model is reported slow only once the slow bound has passed for what it owes (decision_slow_ticks since its turn started, chunk_slow_ticks since its latest chunk request), and is declared hung only after it was reported slow - a slow model is not a hung one.
    kind: always
    holds: not (early_slow_warning or unwarned_deadline)
  - id: well_formed
    statement: Every effect the reactions fire is a transition the machines allow in that state (no internal error).
    kind: always
    holds: not internal_error
  - id: returns_to_hearing
    statement: No deadlock - from every reachable state the system can return to Hearing with the robot still, without an e-stop or a fault.
    kind: leads_to
    source: any
    target: hearing_and_still
    without: [estop, fault]
  - id: can_act_again
    statement: From every reachable state a new [ACT] can move the robot again (after an e-stop, once it is reset), without a fault.
    kind: leads_to
    source: any
    target: acting
    without: [estop, fault]
