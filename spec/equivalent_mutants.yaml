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
drop_guard:retraction_finished_idle:conditions:retraction_current: *view_only

# -- the speech channel's bookkeeping ------------------------------------------------------
drop_reaction:speech_ended_speaking: &left_speaking >-
  A model left in `speaking` after its speech ended is still in Hearing: new input then goes
  to the Standby, whose real decision takes over (as with route_to_active dropped). Only the
  sequence of roles differs.
drop_effect:speech_ended_speaking:self.release: *left_speaking
drop_reaction:speech_ended: &stream_record >-
  speech.finished only clears the core's record of the playing stream; with a stale record a
  later reply cuts a stream that already ended, which does nothing.

# -- faults --------------------------------------------------------------------------------
drop_effect:fault_active_moving:speech.cut: >-
  A fault stops motion; whether the speech channel finishes what it was saying is not
  constrained (the e-stop silences the robot, a worker fault need not).
drop_filter:fault_active_moving:self_in: >-
  The reaction then also stops a robot that is not moving when the Active model faults, which
  changes nothing but an extra Halt record.
drop_filter:fault_active_moving:self_role: >-
  Only the Active model is ever in Action, so self_in already implies the role.
drop_filter:fault_standby:self_role: *earlier_catches_active
drop_effect:robot_fault:latch.set_halt: >-
  A robot fault stops the robot and aborts both models (every loop and retraction ends), so
  nothing can move before a new [ACT], which would clear the HALT latch anyway.
drop_effect:robot_fault:speech.cut: >-
  A robot fault stops motion; whether the speech channel finishes what it was saying is not
  constrained (the e-stop silences the robot, a fault need not).
drop_effect:robot_fault:other.abort: >-
  The robot fault already stopped the robot and aborted the Active model; the Standby can only
  be idle, speaking or thinking, none of which moves the robot, and its later decision is
  handled like any other.

# -- priority pairs that never meet in one tick, or resolve the same either way -------------
swap_priorities:concurrency<->reply: >-
  reply is the Active model's decision in Hearing, concurrency the Standby's while the Active
  model is in Action; the Active model never thinks in Action, so both never meet in one tick.
swap_priorities:action_switching<->voice_interruption: >-
  Both classes are decisions of the Standby, and a model decides once per turn, so they never
  meet in one tick.
swap_priorities:fault<->action_switching: >-
  Either order satisfies every invariant: with the fault first the robot stops and the switch
  then starts the new task from rest; with the switch first the robot retracts and the fault
  only ends the old model's (already preempted) turn.
swap_priorities:voice_interruption<->task_completion: >-
  [END] needs the Active model in Action, and while it acts the Standby's decisions are
  concurrency or action switching, never voice interruption: the two never meet in one tick.
swap_priorities:task_completion<->concurrency: >-
  Either order satisfies every invariant; they differ only in whether the Standby's answer or
  the completion report is the one said last (each reply cuts the other).
swap_priorities:reply<->ignore: &commutes >-
  The two reactions touch different models and neither reads what the other changes, so
  applying them in either order gives the same state and the same commands up to order.
swap_priorities:ignore<->progress: *commutes
swap_priorities:progress<->routing: *commutes
swap_priorities:routing<->bookkeeping: *commutes

# -- the model-free stop path (stop_phrase and the refusals it brings) ----------------------
drop_effect:stop_phrase:latch.set_halt: >-
  The stop preempts every acting or retracting model (their loops are cancelled, a held task is
  dropped) and stops the robot (any retraction ends), so nothing can move before a new [ACT],
  which clears the latch anyway: defence in depth, as for the [HALT] reactions.
drop_effect:stop_phrase:inputs.supersede_older: >-
  Without it an older turn still thinking goes on: an [ACT] of it is refused (before_stop_heard
  holds for every utterance up to the stop's) and a reply is spoken as a reply. No invariant
  asks that an older question go unanswered after a stop; the effect keeps the [HALT]'s
  behaviour (a stop drops the requests before it).
drop_effect:stop_phrase:other.preempt: >-
  The other model is the Standby: it never drives the robot (one_driver), a reply it speaks is
  released by speech.cut earlier in the same reaction, and a thinking model keeps its turn under
  preempt, which then only drops a reply waiting for its text, which a thinking model in the
  explored worlds does not have.
drop_effect:act_refused_stop_active:inputs.supersede_older: *active_is_oldest
drop_effect:act_refused_stop_active:speech.cut: >-
  The only [ACT] refused for a stop is that of the stop's own utterance (older thinking turns
  were superseded by the stop), routed to the Active model after the stop cut the voice. While
  it thinks as the Active model nobody speaks: the Standby's reply would interrupt and take the
  Active role (then act_refused_stop_standby, which cuts), and no task runs to report on.
drop_effect:act_refused_stop_standby:other.preempt: >-
  The other model is Active because its reply interrupted after the stop (the stop preempted
  both models, and nothing moves before a newer [ACT] supersedes this turn): it is idle, or
  speaking and released by speech.cut earlier in the same reaction.
drop_filter:act_refused_stop_standby:self_role: *earlier_catches_active
