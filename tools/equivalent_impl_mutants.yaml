# Implementation mutants (tools/impl_mutants.py) that are equivalent: the mutated code behaves
# exactly like the original, so no test or invariant can kill it.
#
# One entry per mutant:   <mutant id>: <why it changes no observable behaviour (> 20 characters)>
# Ids come from `python tools/impl_mutants.py list`; they hold no line numbers and follow the
# code (an id disappears when the mutated code changes, and tests/fsm/test_impl_mutants.py then
# asks for the entry to be removed). Prefer a new test or invariant over an entry here.

# -- monitors: the order-free form of open obligations in a snapshot -------------------------
monitors:_sorted_obligations:return_none:01053eca: >-
  With no obligation open the snapshot holds None instead of (); every snapshot then uses the
  same form, restore treats both as none open, so equality, hashing and verdicts are unchanged.
monitors:_sorted_obligations:off_by_one:99742baf: >-
  `len(open_) < 1` instead of `< 2`: a single open obligation is sorted instead of copied, and
  sorting one item gives the same tuple.

# -- core: guards that can never decide --------------------------------------------------------
core:Core._forget_turn:swap_func:a9e2e50b: >-
  `all` instead of `any` in "unless its speech is still due": a slot whose speech_turn is set
  never has that turn's text waiting (_try_speak pops the text the moment both are known, and
  every path that sets either calls it), so the guard is never what keeps a text; with `all`
  the same texts are dropped, and none of them would ever be read.

# -- core: the stop phrase's utterance -----------------------------------------------------------
core:Core._fx_set_stop_heard:cmp_flip:b13c751e: >-
  `uid >= self._stop_heard` instead of `>`: for an equal uid the assignment stores the value
  already held, so the state after is the same.

# -- robot_model: a field read only in another phase ---------------------------------------------
robot_model:AbstractRobot.after_command:off_by_one:27977e13: >-
  A stop of a still arm leaves it still with rest_in -1 instead of 0. rest_in is read only
  while the arm is stopping (at_rest_within answers True for any still arm first, at_tick
  returns a still arm as it is), and every command that makes the arm move or stop sets it
  anew; the value only ever shows in the monitor's snapshot, where it makes an equal state
  look new (more states, the same verdicts).
robot_model:AbstractRobot.at_tick:off_by_one:97973091: >-
  The arm come to rest after a stop is still with rest_in -1 instead of 0: the same field, read
  only while stopping and set anew by the next stop or motion, as the entry above.

# -- core: defences behind the spec's own transitions (tests/fsm/test_core_defences.py reaches
#    the ones a parser bug can; these no input can) -------------------------------------------
core:_Slot._end_turn:drop_stmt:f7b7166c: >-
  `if self.turn is None: return` dropped: every trigger that ends a turn (hear, supersede,
  abort, fail) fires only from thinking, and a thinking model always holds its turn
  (start_turn sets it on entry, clear_turn runs only as its decision takes it out of thinking),
  so the early return is never taken.
core:Core._on_model_output:break_continue:aca90c7e: >-
  `continue` -> `break` for a finished reply text of a turn no slot holds or will speak: such
  an output is never live when its next piece arrives (_drop_dead_outputs keeps an output only
  while its model's slot holds the turn or some slot's speech_turn is it, and only this model's
  slot can hold it), so the branch is never taken.
core:Core._on_model_output:drop_stmt:1b5a1175: >-
  `continue` dropped, for the same branch as the `break` entry above: never taken, because an
  output whose turn no slot holds or will speak is dropped at the end of every handle().
core:Core._queue_decision:and_or:3f139a04: >-
  `slot.turn != turn and slot.state != 'thinking'` instead of `or`, reached only with the
  turn's output live: then the model's slot holds the turn (and is thinking: a slot holds a
  turn only while thinking) or is to speak it (and is not thinking: starting a new turn drops
  the speech of the old one), so both sides are always equal and `and` decides as `or`.
core:Core._drain_errors:off_by_one:87925357: >-
  The internal fault's arrival number 0 -> 1: an arrival number is read only by the e-stop's
  latch and the reset_after_estop guard, neither of which a fault's reaction involves, and this
  item is applied at once, never sorted among the queued ones.
core:Core._drain_errors:off_by_one:3037c28b: >-
  The internal fault's arrival number 0 -> -1: as for 0 -> 1, the number of an item applied at
  once is read only by e-stop and reset reactions, and a fault is neither.

# -- monitors: a branch another one always precedes ---------------------------------------------
monitors:Monitor._observe_command:drop_stmt:94184c92.3: >-
  The fault of the model that owes a task not clearing the owed task: a task is owed only while
  the retraction before it runs (the [ACT] acted on with nothing to retract starts its loop in
  the same reaction), so the robot moves, and the owner's fault then is fault_active_moving,
  whose Halt (earlier in the same step) clears the owed task already; a robot fault halts too.

# -- control_language: when a '[' that cannot start a token becomes text --------------------------
control_language:ControlLanguageParser._drain:cmp_flip:ffd8594b: >-
  `len(buffer) <= 14` instead of `< 14` for an unmatched '[' with no ']': a 14-character buffer
  holds '[' and 13 more characters, one more than the longest token's 12, so it can never become
  a token; waiting one more chunk before passing '[' on as text only delays plain text, which
  yields no parse event, and the finished output (decision, speech, instruction, flags) is the same.

# -- core and spec: defences and strictness no input reaches --------------------------------------
core:Core._match:break_continue:aca90c7e.5: >-
  A reaction whose `unless` guard holds is skipped with `break` instead of `continue`: the only
  reaction with one (execute_chunk, unless halt_latched or estop_latched) is the last candidate
  for chunk_ready, and in reachable states no chunk arrives for the current epoch of an acting
  model while a latch is set (the reaction that sets a latch cancels the loop; a new loop starts
  only once the latch is cleared), so there is never a later candidate to skip or reach.
core:Core._match:drop_stmt:1b5a1175.5: >-
  The `unless` guard of a reaction ignored (`continue` -> `pass`): as for the `break` entry, no
  reachable state has the latch set when a current chunk meets an acting model (issue 17: "the
  latch is never true at any motion command"); only the all-states table test reaches the line.
core:Core._record:drop_stmt:f7b7166c.2: >-
  A decision recorded without its utterance: every record.* effect belongs to a decision.*
  reaction, and _queue_decision always queues those with the uid of the thinking slot's turn,
  so the early return for a missing uid is never taken.
spec:Spec.with_deadlines:bool_flip:632c8aba: >-
  `zip(DEADLINES, (decision, chunk), strict=False)`: both sides always have two items, so
  strictness never matters.
monitors:_plan:drop_stmt:5b30fd97: >-
  `break` dropped after the planner finds an assignment that falsifies the formula: the loop
  then tries the remaining assignments, which can only set can_fail to True again; the plan is
  the same, only found later.
monitors:_plan:break_continue:111824b2: >-
  `break` -> `continue` in the same search: the remaining assignments are tried, can_fail stays
  True, and the plan is the same.
control_language:ControlLanguageParser._text_piece:off_by_one:a9ccaf6e: >-
  `max(-1, cap - kept)` instead of `max(0, ...)` when a piece would pass the raw cap: what is
  kept never exceeds the cap (only truncated pieces are added), so `cap - kept` is never
  negative and both give the same slice (also checked chunk by chunk on 60,000 random outputs).
monitors:_freezer:cmp_flip:d4b07f90: &sort_one >-
  The freezers skip sorting a container of fewer than two items, only to save the sort: sorting
  one item (or none), as `len(...) >= 1` or `> 0` then does, gives the same tuple of its items.
  (The same for the four containers kinds: model-keyed dicts, id-keyed dicts, (model, id) sets,
  id sets.)
monitors:_freezer:off_by_one:c078c9dd: *sort_one
monitors:_freezer:cmp_flip:60a9e122: *sort_one
monitors:_freezer:off_by_one:f79e62b2: *sort_one
monitors:_freezer:cmp_flip:ab262a8a: *sort_one
monitors:_freezer:off_by_one:52211103: *sort_one
monitors:_freezer:cmp_flip:3ed2f002: *sort_one
monitors:_freezer:off_by_one:ac0c7ee9: *sort_one
control_language:<module>:off_by_one:b8636954: >-
  `_MAX_TOKEN_LEN` 14 -> 15: a buffer of '[' and 13 capitals, which can no longer become a token
  (tokens have at most 12), waits for the next piece instead of being read as text at once.
  Text yields no event until its section ends, and the next piece can only show the '[' to be
  text (no token matches 14 or more characters), so the events and the parse are the same;
  only when the text is read differs.
control_language:ControlLanguageParser.finish:and_or:2114f717: >-
  `and` -> `or` in the act_without_inst test of finish(): the instruction list is made exactly
  when the instruction section begins (the only assignments to either, in _token), and no
  section follows it, so "not in the instruction section" and "no instruction list" are the
  same condition for every output.
