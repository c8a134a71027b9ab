"""The fixed vocabulary the spec composes: event kinds, guards, effects, callbacks, atoms.

The spec decides *which* of these happen *when*; this module only names them so
the schema can reject a spec that refers to something the core cannot do.
"""

from __future__ import annotations

DECISIONS = ("respond", "act", "halt", "end", "ignore", "malformed")

EVENT_KINDS = (
    "utterance",
    "estop",
    "estop_reset",
    "stop_heard",  # a stop phrase in an utterance, from a detector that involves no model
    *(f"decision.{d}" for d in DECISIONS),
    "task_complete",
    "chunk_ready",
    "chunk_executed",
    "retraction_done",
    "speech_finished",
    "fault",
    "deadline",
    "robot_fault",
)

# Guards a reaction may require (`conditions`) or forbid (`unless`).
REACTION_GUARDS = (
    "turn_current",  # the event's turn is the model's live turn
    "epoch_current",  # the event's action epoch is the model's live action loop
    "chunk_current",  # the executed chunk is the last one sent to the robot
    "retraction_current",  # the retraction reported done is the one in progress
    "stream_current",  # the speech stream reported finished is the one playing
    "estop_latched",
    "reset_after_estop",  # the reset arrived after the e-stop that latched
    "halt_latched",
    "before_stop_heard",  # the decision's utterance is no newer than the latest stop phrase heard
    "arm_away",  # the arm has moved since it last came back along its action stack
)

# Guards a model-machine transition may use.
MODEL_GUARDS = ("owns_speech",)

# Callbacks a model-machine transition may name (before / after / prepare).
MODEL_CALLBACKS = (
    "start_turn",  # allocate a turn id, start controller inference on the routed utterance
    "cancel_turn",  # cancel inference; the utterance is recorded as superseded
    "fail_turn",  # cancel inference; the utterance is recorded as failed
    "finish_turn",  # the turn produced its decision and owes nothing more
    "queue_speech",  # the turn's speech is to be spoken when its text is complete
    "hold_task",  # keep the decided instruction until retraction is done
    "start_action",  # new action epoch; start the action loop on the instruction
    "stop_action",  # end the action loop (if any) and drop its pending task
    "drop_speech",  # a reply still waiting for its text is not said
)

GLOBAL_EFFECTS = (
    "robot.stop_estop",
    "robot.stop_halt",
    "robot.stop_fault",
    "robot.stop_task_end",
    "robot.retract",
    "robot.execute_chunk",
    "robot.chunk_done",
    "robot.retraction_finished",
    "latch.set_estop",
    "latch.clear_estop",
    "latch.set_halt",
    "latch.clear_halt",
    "latch.set_stop_heard",  # remember the utterance of the stop phrase (before_stop_heard)
    "speech.cut",
    "speech.finished",
    "inputs.supersede_older",
    "record.halted",
    "record.acted",
    "record.answered",
    "record.ignored",
    "record.refused",
    "record.fault",
)

PATTERN_NAMES = (
    "estop",
    "emergency_stop",
    "fault",
    "action_switching",
    "voice_interruption",
    "task_completion",
    "concurrency",
    "reply",
    "ignore",
    "progress",
    "routing",
    "bookkeeping",
)

INVARIANT_KINDS = ("always", "bounded_response", "leads_to")
