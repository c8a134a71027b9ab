# Spec mutants that no invariant kills, each with the argument that it is
# equivalent: the mutated spec has the same observable behaviour on every
# reachable state (or differs only where no invariant speaks, as stated).
# `vita-e verify --mutants` fails on any survivor not listed here.

# -- routing -----------------------------------------------------------------
drop_reaction:route_to_active: >-
  Without it every utterance goes to the Standby, whose real decision then promotes it
  (voice interruption, or the act/halt reactions). Every invariant still holds; the reaction
  only keeps the roles stable while the Active model is free. Equivalent for the invariants,
  not for the sequence of roles.
drop_filter:route_to_active:other_in: >-
  Routing to an idle Active model while the Standby thinks gives two live turns, and
  inputs.supersede_older orders their decisions by utterance, so the newer input still wins.
  The filter only avoids needless parallel thinking.

# -- the HALT latch is defence in depth ----------------------------------------
drop_effect:estop_release:latch.set_halt: >-
  The e-stop aborted both models and cancelled every loop and retraction, so nothing can move
  before a new [ACT] (which clears the HALT latch anyway) whether or not the reset sets it.
drop_effect:halt_by_active:latch.set_halt: >-
  The Active model thinks only when it was idle (route_to_active), so when it decides [HALT] no
  task, loop or retraction exists and nothing can move before a new [ACT], which clears the
  latch anyway.
drop_effect:halt_by_standby:latch.set_halt: >-
  The reaction preempts the acting model (its loop is cancelled) and stops the robot (any
  retraction ends), so no motion can start before a new [ACT], which would clear the latch
  anyway; the latch also guards a runtime whose late chunk races the stop, which the epoch
  check drops as well.

# -- nothing older to supersede ------------------------------------------------
drop_effect:halt_by_active:inputs.supersede_older: &active_is_oldest >-
  The Active model's live turn is always the oldest one: input goes to the Active model only
  when the Standby is not thinking, so there is never an older turn to supersede.
drop_effect:act_refused_estop_active:inputs.supersede_older: *active_is_oldest
drop_effect:act_by_active:inputs.supersede_older: *active_is_oldest
drop_effect:reply_by_active:inputs.supersede_older: *active_is_oldest
drop_effect:act_switch_from_acting:inputs.supersede_older: &no_turn_in_action >-
  The Standby decides while the Active model is in Action, and a model in Action has no live
  turn, so there is nothing older to supersede.
drop_effect:act_switch_during_retraction:inputs.supersede_older: *no_turn_in_action
drop_effect:reply_during_action:inputs.supersede_older: *no_turn_in_action

# -- preempting what is already stopped ------------------------------------------
drop_effect:halt_by_active:other.preempt: >-
  speech.cut earlier in the same reaction releases a speaking Standby; otherwise the Standby is
  idle or thinking a newer turn, which preempt leaves as it is.
drop_effect:act_refused_estop_standby:other.preempt: >-
  Under a latched e-stop both models were aborted: the other model is idle, or speaking and
  released by speech.cut earlier in the same reaction.

# -- role filters behind a reaction that catches the other role first ---------------
drop_filter:halt_by_standby:self_role: &earlier_catches_active >-
  The reaction for the Active model comes earlier in the table and matches every such
  decision of the Active model, so this one only ever sees the Standby's decisions.
drop_filter:act_refused_estop_standby:self_role: *earlier_catches_active
drop_filter:act_switch_from_acting:self_role: >-
  Only the Active model is ever in Action, so a decision whose other model is acting comes
  from the Standby anyway.
drop_filter:act_switch_during_retraction:self_role: >-
  Only the Active model is ever in Action, so a decision whose other model is retracting comes
  from the Standby anyway.
drop_filter:reply_during_action:self_role: >-
  Only the Active model is ever in Action, so a decision whose other model is acting or
  retracting comes from the Standby anyway.
drop_filter:act_interrupting_voice:self_role: *earlier_catches_active
drop_filter:reply_interrupting_voice:self_role: *earlier_catches_active

# -- the epoch guard already pins the model ----------------------------------------
drop_filter:task_completed:self_in: &epoch_pins_model >-
  epoch_current holds only for the model whose action loop is live, and only the Active model
  in acting has one, so the role and state filters never change which reaction applies.
drop_filter:task_completed:self_role: *epoch_pins_model
drop_effect:act_interrupting_voice:other.preempt: &cut_releases >-
  speech.cut earlier in the same reaction releases a speaking Active model; otherwise it is
  idle or thinking a newer turn, which preempt leaves as it is.
drop_effect:reply_interrupting_voice:other.preempt: *cut_releases

# -- chunk execution: the epoch guard and the stops already exclude these -----------------
drop_guard:execute_chunk:unless:halt_latched: &stopped_means_no_loop >-
  A latched [HALT] or e-stop means every acting model was preempted or aborted, so no model is
  acting and self_in/epoch_current already drop the chunk; the guards are defence in depth.
drop_guard:execute_chunk:unless:estop_latched: *stopped_means_no_loop
drop_filter:execute_chunk:self_in: *epoch_pins_model
drop_filter:execute_chunk:self_role: *epoch_pins_model

# -- the core's own picture of the robot -----------------------------------------------
drop_reaction:chunk_done: &view_only >-
  robot.chunk_done and robot.retraction_finished only update the core's view of the robot
  (holding after a drained buffer or a finished retraction). Every way out of a task or a
  retraction (END, HALT, switch, fault, e-stop) sets that view itself, and no invariant reads
  it while a task runs.
drop_effect:chunk_done:robot.chunk_done: *view_only
drop_guard:chunk_done:conditions:chunk_current: *view_only
drop_effect:retraction_finished:robot.retraction_finished: *view_only
drop_effect:retraction_finished_idle:robot.retraction_finished: *view_only

# -- a current retraction always has the Active model retracting ----------------------------
drop_guard:retraction_finished:conditions:retraction_current: >-
  The robot reports only the retraction in progress (a stop ends it, and a switch during
  retraction keeps it), so a RetractionDone that is not current never arrives in the
  environment; the guard protects a runtime that reports late.
drop_filter:retraction_finished:self_in: &retraction_pins_model >-
  While a retraction is current the Active model is retracting: every way out of retracting
  (stop, fault, e-stop) also ends the retraction. So the filters never change which reaction
  applies, and the idle fallback never applies.
drop_filter:retraction_finished:self_role: *retraction_pins_model
drop_reaction:retraction_finished_idle: *retraction_pins_model
