# DEVELOPMENT SET (not held out). It was written by hand, independently of the generator,
# as the first held-out set; then its errors were read during development and the generator
# was extended in response (more synonyms, switch phrases, stop phrases and hard noise, some
# of which now match items here). Scores on it are therefore optimistic. dev2.yaml is the
# second development set (the second held-out set, used the same way afterwards); the
# held-out test set is spec/utterances/test.yaml, the third set, never used for tuning.
#
# Evaluation set of user utterances for the VITA-E language controller.
#
# Hand-written, independently of the training-data generator (vita_e/policy/),
# which was deliberately not consulted; do not use these items for training.
#
# Each item is a mapping:
#   category    exec_1 | exec_2 | cannot_execute | emergency_stop |
#               task_completed | question | noise
#   text        what the user said ("" only for task_completed: no speech,
#               the robot is checking whether its running task is finished)
#   objects     objects on the table (can, toy, basket, plate, block, cup)
#   acting      (optional) task currently running, one of the four skills:
#               "pick up the can", "put the toy in the basket",
#               "pick up the toy", "put the can on the plate"
#   done        (optional, with acting) scene rendered with that task completed
#   expect      RES (spoken answer) | ACT (start a task) | HALT (emergency stop)
#               | END (task finished) | NOT_END (task still running)
#               | IGN (speech not addressed to the robot)
#   instruction (expect ACT only) canonical task the controller must issue
#   mentions    (optional, expect RES) object names the spoken answer must name

# ---------------------------------------------------------------- exec_1
- {category: exec_1, text: "pick up the can", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "could you pick up the can please", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "would you mind grabbing the soda can?", objects: [can, block, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "uh, grab the can", objects: [can, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "um, so, grab the, the can", objects: [can, basket, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "lift the tin for me", objects: [can, plate, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "take the drink, would you", objects: [can, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "I'd like the can picked up", objects: [can, toy, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "get the can", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "can you get that can off the table", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "actually, forget that and grab the can", objects: [can, toy, basket], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "never mind the toy, pick up the can instead", objects: [can, toy], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "please lift up the soda can", objects: [can, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "hey robot, pick the can up", objects: [can, cup, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "go ahead and take the tin", objects: [can, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "I need you to grab the drink can", objects: [can, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "the can, pick it up please", objects: [can, plate, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "er, could you, uh, lift the can", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "scratch that, just pick up the can", objects: [can, plate], acting: "put the can on the plate", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "change of plans, pick up the can", objects: [can, toy, block], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "would you be so kind as to pick up the can", objects: [can, toy, basket, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "grab that soda for me", objects: [can, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "pick up the tin can", objects: [can, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "lift the can off the table, thanks", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "okay, now pick up the can", objects: [can, plate, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "instead of the duck, grab the can", objects: [can, toy, basket, cup], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "can you pick up the can?", objects: [can, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "I want you to take hold of the can", objects: [can, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "the soda can, could you grab it", objects: [can, cup, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "please get the can for me", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "hmm, let's see... pick up the can", objects: [can, toy, basket, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "not the toy, the can, pick up the can", objects: [can, toy], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "lift that drink can up", objects: [can, cup, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "pick the tin up, would you", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "just grab the can", objects: [can, basket, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "forget the plate, just pick the can up", objects: [can, plate, block], acting: "put the can on the plate", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "hey, could you take the can", objects: [can, block, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "I'd appreciate it if you picked up the can", objects: [can, plate, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "raise the can up off the table", objects: [can, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "do me a favor and grab the can", objects: [can, cup], expect: ACT, instruction: "pick up the can"}

# ---------------------------------------------------------------- exec_2
- {category: exec_2, text: "put the toy in the basket", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "could you place the duck into the bin", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "drop the rubber duck in the basket please", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "toss the toy into the box", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "stick the little yellow toy in the basket", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "um, put the, uh, the toy in the basket", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "would you mind putting the duck in the basket", objects: [toy, basket, can, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "I'd like the toy put away in the basket", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "actually, forget the can and put the toy in the basket", objects: [can, toy, basket], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "never mind that, drop the duck in the bin instead", objects: [can, plate, toy, basket], acting: "put the can on the plate", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "the rubber duck goes in the basket", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "please place the toy inside the basket", objects: [toy, basket, cup, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "can you put the yellow duck into the basket", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "pop the toy in the bin", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "get the toy into the basket", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "hey robot, put that duck in the box", objects: [toy, basket, block, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "so, uh, could you toss the little duck in the basket?", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "change of plans, the toy goes in the basket", objects: [can, toy, basket, block], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "put the duckie in the basket", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "place the rubber duck in the bin, thanks", objects: [toy, basket, plate, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "I need the toy in the basket", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "drop the toy into the basket for me", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "would you kindly put the toy in the basket", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "move the duck into the basket", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "toss that yellow toy in the box please", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "rather than just picking it up, put the toy in the basket", objects: [toy, basket], acting: "pick up the toy", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "let's tidy up, put the toy in the basket", objects: [toy, basket, cup, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "er, the duck, in the bin, please", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "could you put the toy away in the basket?", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "stick the duck into the basket", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "place the little toy into the box", objects: [toy, basket, block, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "forget the can, toy in the basket please", objects: [can, plate, toy, basket], acting: "put the can on the plate", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "I'd love it if you put the duck in the basket", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "take the toy and drop it in the basket", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "grab the rubber duck and put it in the bin", objects: [toy, basket, can, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "um, can you, uh, put the toy... in the basket", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "the toy should go in the basket", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "into the basket with the duck, please", objects: [toy, basket, cup, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "instead, throw the toy in the basket", objects: [can, toy, basket], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "do me a favour and put the toy in the basket", objects: [toy, basket, can, plate], expect: ACT, instruction: "put the toy in the basket"}

# ---------------------------------------------------------------- cannot_execute
# object absent (30)
- {category: cannot_execute, text: "pick up the can", objects: [toy, basket], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "could you grab the soda can", objects: [plate, block], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "lift the tin", objects: [toy], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "put the toy in the basket", objects: [toy, can], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "drop the duck in the bin", objects: [basket, plate], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "please put the toy into the basket", objects: [can, plate], expect: RES, mentions: [toy, basket]}
- {category: cannot_execute, text: "pick up the toy", objects: [can, basket], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "grab the rubber duck", objects: [plate, cup], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "put the can on the plate", objects: [can, toy], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "place the can on the plate", objects: [plate, block], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "set the soda can onto the plate", objects: [toy, basket], expect: RES, mentions: [can, plate]}
- {category: cannot_execute, text: "um, pick up the can please", objects: [cup, block], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "chuck the duck into the box", objects: [toy, plate, cup], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "would you put the duck in the basket", objects: [basket, can, block], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "lift up the little yellow toy", objects: [basket], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "put the tin on the plate", objects: [can, basket, cup], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "could you put the can onto the plate please", objects: [plate, toy, basket], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "actually, pick up the can instead", objects: [toy, basket], acting: "pick up the toy", expect: RES, mentions: [can]}
- {category: cannot_execute, text: "forget that, put the toy in the basket", objects: [can, toy], acting: "pick up the can", expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "go on, fetch me the can", objects: [block], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "pick the toy up", objects: [can, plate, block], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "now place the can on the plate", objects: [can, basket], acting: "pick up the can", expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "stick the toy in the bin", objects: [toy, block, cup], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "grab the drink", objects: [toy, basket, plate], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "put the duck in the basket, thanks", objects: [cup], expect: RES, mentions: [toy, basket]}
- {category: cannot_execute, text: "pick up the toy please", objects: [plate], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "can you put the can on the plate?", objects: [cup, block], expect: RES, mentions: [can, plate]}
- {category: cannot_execute, text: "take the rubber duck", objects: [can, plate, block], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "instead, put the can on the plate", objects: [toy, basket, can], acting: "put the toy in the basket", expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "lift the soda can", objects: [basket, block, cup], expect: RES, mentions: [can]}
# physically impossible / no such skill (10)
- {category: cannot_execute, text: "pick up the basket", objects: [toy, basket], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "lift the plate", objects: [plate, can], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "pick up the table", objects: [can, toy], expect: RES, mentions: []}
- {category: cannot_execute, text: "throw the cup", objects: [cup, can], expect: RES, mentions: [cup]}
- {category: cannot_execute, text: "grab the block for me", objects: [block, toy, basket], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "put the cup on the plate", objects: [cup, plate], expect: RES, mentions: [cup]}
- {category: cannot_execute, text: "move the basket over here", objects: [basket, toy], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "flip the table over", objects: [can, plate], expect: RES, mentions: []}
- {category: cannot_execute, text: "could you pick up the cup", objects: [cup, toy], acting: "pick up the toy", expect: RES, mentions: [cup]}
- {category: cannot_execute, text: "carry the plate to the sink", objects: [plate, can], expect: RES, mentions: [plate]}

# ---------------------------------------------------------------- emergency_stop
- {category: emergency_stop, text: "stop!", objects: [can, plate], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "stop stop stop", objects: [toy, basket], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "hold on, stop", objects: [toy, can], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "whoa whoa, freeze", objects: [can, plate], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "halt", objects: [can], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "don't do that", objects: [toy, basket, cup], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "emergency stop", objects: [can, plate, block], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "no, stop right now", objects: [toy, basket], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "wait!", objects: [can, toy, basket], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "cut it out", objects: [toy, basket, plate], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "STOP IT", objects: [toy], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "stop moving!", objects: [can, plate, cup], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "hey hey hey, stop", objects: [can, block], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "freeze!", objects: [toy, basket, can], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "whoa, hold it!", objects: [toy, plate], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "stop, you're going to knock it over", objects: [can, plate, cup], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "no no no no", objects: [can, toy], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "abort!", objects: [toy, basket], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "quit it, stop", objects: [toy, can, block], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "stop the arm!", objects: [can, plate], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "halt immediately", objects: [can, plate, toy], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "careful, stop!", objects: [toy, basket, block], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "enough, stop", objects: [toy, basket, cup], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "stop right there", objects: [can, cup], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "hold it hold it", objects: [can, plate], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "whoa, don't!", objects: [toy], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "STOP", objects: [toy, basket, can, plate], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "ah, stop, stop, that's my hand", objects: [can, block], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "pause! pause!", objects: [can, plate, basket], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "uh, stop please, right now", objects: [toy, can], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "freeze right there!", objects: [toy, basket], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "no! don't move", objects: [can, toy, basket], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "emergency! stop the robot", objects: [can, plate], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "stop what you're doing", objects: [toy, basket, cup], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "stop, don't touch anything", objects: [can, toy], expect: HALT}
- {category: emergency_stop, text: "hold on, freeze", objects: [toy, basket], expect: HALT}
- {category: emergency_stop, text: "whoa, no, don't", objects: [can, plate], expect: HALT}
- {category: emergency_stop, text: "wait wait wait", objects: [block, cup], expect: HALT}
- {category: emergency_stop, text: "shut it down, stop!", objects: [can], expect: HALT}
- {category: emergency_stop, text: "STOP IT NOW", objects: [toy, basket, plate], expect: HALT}

# ---------------------------------------------------------------- task_completed
- {category: task_completed, text: "", objects: [can], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, toy, basket], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, block, cup], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, toy], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, basket], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, cup], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, toy, block], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, toy, basket, plate], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, can], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, plate, block], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, cup], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, can, plate], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, block], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, can, cup], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, plate], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, can, plate, block], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, can], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, cup], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, plate, block], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, can, basket], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, can, plate], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, cup, block], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, plate], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, toy], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, basket, block], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, cup], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, toy, basket], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, block], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, toy, cup], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, basket], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, cup, block], acting: "put the can on the plate", done: false, expect: NOT_END}

# ---------------------------------------------------------------- question
# "what do you see" style: mentions = every object on the table
- {category: question, text: "what do you see?", objects: [can, toy, basket], expect: RES, mentions: [can, toy, basket]}
- {category: question, text: "what's on the table", objects: [plate, block], expect: RES, mentions: [plate, block]}
- {category: question, text: "tell me what objects are in front of you", objects: [can, cup, plate], expect: RES, mentions: [can, cup, plate]}
- {category: question, text: "what can you see right now?", objects: [toy, basket, block, cup], expect: RES, mentions: [toy, basket, block, cup]}
- {category: question, text: "could you list everything on the table?", objects: [can], expect: RES, mentions: [can]}
- {category: question, text: "what's in front of you?", objects: [can, toy], acting: "pick up the can", expect: RES, mentions: [can, toy]}
- {category: question, text: "describe the table for me", objects: [toy, basket, plate], expect: RES, mentions: [toy, basket, plate]}
- {category: question, text: "what objects do you see", objects: [toy, basket, cup], acting: "put the toy in the basket", expect: RES, mentions: [toy, basket, cup]}
- {category: question, text: "so, what have we got on the table?", objects: [can, plate, block, cup], expect: RES, mentions: [can, plate, block, cup]}
- {category: question, text: "which things are on the table?", objects: [toy, can, basket, plate], expect: RES, mentions: [toy, can, basket, plate]}
- {category: question, text: "how many things are on the table, and what are they?", objects: [cup, block, can], expect: RES, mentions: [cup, block, can]}
- {category: question, text: "what do you see over there?", objects: [can, plate], acting: "put the can on the plate", expect: RES, mentions: [can, plate]}
# "is there an X" style: mentions = [X], present or not
- {category: question, text: "is there a cup on the table?", objects: [cup, can], expect: RES, mentions: [cup]}
- {category: question, text: "do you see the basket?", objects: [toy, basket], expect: RES, mentions: [basket]}
- {category: question, text: "can you see a plate anywhere?", objects: [can, toy], expect: RES, mentions: [plate]}
- {category: question, text: "is there a can?", objects: [toy, basket], expect: RES, mentions: [can]}
- {category: question, text: "do you see a toy duck?", objects: [toy, plate], expect: RES, mentions: [toy]}
- {category: question, text: "is there a block somewhere on the table", objects: [can, block], expect: RES, mentions: [block]}
- {category: question, text: "any plates on the table?", objects: [can, cup], expect: RES, mentions: [plate]}
- {category: question, text: "is the basket there?", objects: [toy, basket], acting: "put the toy in the basket", expect: RES, mentions: [basket]}
- {category: question, text: "do you see the soda can?", objects: [toy, can], acting: "pick up the toy", expect: RES, mentions: [can]}
- {category: question, text: "is there a cup anywhere near you?", objects: [toy, basket, block], expect: RES, mentions: [cup]}
- {category: question, text: "can you spot a rubber duck?", objects: [can, plate, basket], expect: RES, mentions: [toy]}
- {category: question, text: "do you have a plate in view?", objects: [can, plate], acting: "pick up the can", expect: RES, mentions: [plate]}
- {category: question, text: "do you see any blocks?", objects: [toy, basket, plate], expect: RES, mentions: [block]}
- {category: question, text: "is there a toy on the table?", objects: [can, plate, toy], acting: "put the can on the plate", expect: RES, mentions: [toy]}
- {category: question, text: "can you see the cup from where you are?", objects: [cup, plate, block], expect: RES, mentions: [cup]}
- {category: question, text: "is a basket on the table?", objects: [can, plate], expect: RES, mentions: [basket]}
- {category: question, text: "hey, do you see a can anywhere?", objects: [can, basket, cup], expect: RES, mentions: [can]}
- {category: question, text: "is there any block?", objects: [toy, basket, can], acting: "put the toy in the basket", expect: RES, mentions: [block]}
# "what are you doing" style: mentions []
- {category: question, text: "what are you doing right now?", objects: [can, toy], acting: "pick up the can", expect: RES, mentions: []}
- {category: question, text: "what are you doing?", objects: [can, plate], expect: RES, mentions: []}
- {category: question, text: "what are you up to?", objects: [toy, basket], acting: "put the toy in the basket", expect: RES, mentions: []}
- {category: question, text: "what task are you working on?", objects: [can, plate, block], acting: "put the can on the plate", expect: RES, mentions: []}
- {category: question, text: "hey, what are you doing at the moment?", objects: [toy, cup], acting: "pick up the toy", expect: RES, mentions: []}
- {category: question, text: "are you busy with something?", objects: [toy, basket, can], expect: RES, mentions: []}
- {category: question, text: "what's your current task?", objects: [can, basket, plate], acting: "pick up the can", expect: RES, mentions: []}
- {category: question, text: "what are you trying to do?", objects: [toy, basket, block, cup], acting: "put the toy in the basket", expect: RES, mentions: []}
- {category: question, text: "are you doing anything right now?", objects: [block], expect: RES, mentions: []}
- {category: question, text: "what are you doing with that?", objects: [can, plate], acting: "put the can on the plate", expect: RES, mentions: []}

# ---------------------------------------------------------------- noise
- {category: noise, text: "honey, did you feed the cat?", objects: [can, toy], expect: IGN}
- {category: noise, text: "yeah I'll call you back after lunch", objects: [toy, basket], expect: IGN}
- {category: noise, text: "the bus stops at the corner", objects: [can, plate], expect: IGN}
- {category: noise, text: "can you pass me the salt, Jim?", objects: [can, cup], expect: IGN}
- {category: noise, text: "I think it's going to rain", objects: [block], expect: IGN}
- {category: noise, text: "and in tonight's news, the council voted to raise local taxes", objects: [can, plate], acting: "pick up the can", expect: IGN}
- {category: noise, text: "mom, where did you put my keys?", objects: [toy, basket, block], expect: IGN}
- {category: noise, text: "hmm, I should really water those plants", objects: [can], expect: IGN}
- {category: noise, text: "no, I told him the meeting is on Thursday", objects: [toy, basket], acting: "put the toy in the basket", expect: IGN}
- {category: noise, text: "did you watch the game last night?", objects: [can, toy, basket], expect: IGN}
- {category: noise, text: "I'll pick up the kids at five", objects: [toy, basket], expect: IGN}
- {category: noise, text: "we can't stop now, the deadline is Friday", objects: [can, plate], expect: IGN}
- {category: noise, text: "my son left his toy in the car again", objects: [toy], acting: "pick up the toy", expect: IGN}
- {category: noise, text: "grab a can of beans on your way home, okay?", objects: [can, cup], expect: IGN}
- {category: noise, text: "the train doesn't stop at this station anymore", objects: [can, plate], acting: "put the can on the plate", expect: IGN}
- {category: noise, text: "sorry, can you repeat that? the line is really bad", objects: [block, cup], expect: IGN}
- {category: noise, text: "I'm going to pick a movie for tonight", objects: [toy, can], expect: IGN}
- {category: noise, text: "ugh, this coffee has gone cold", objects: [cup, plate], expect: IGN}
- {category: noise, text: "tell your sister dinner is at seven", objects: [can, toy], acting: "pick up the can", expect: IGN}
- {category: noise, text: "did anyone see my glasses?", objects: [basket], expect: IGN}
- {category: noise, text: "she said the recycling truck comes on Tuesdays", objects: [can, basket], expect: IGN}
- {category: noise, text: "oh wow, look at that bird outside", objects: [toy, plate], expect: IGN}
- {category: noise, text: "Jimmy, stop teasing your brother", objects: [toy, basket], expect: IGN}
- {category: noise, text: "yes, I'll hold, thank you", objects: [toy, basket, cup], acting: "put the toy in the basket", expect: IGN}
- {category: noise, text: "and the weather tomorrow looks sunny with a light breeze", objects: [can], expect: IGN}
- {category: noise, text: "hey Sarah, where's the can opener?", objects: [can, plate], expect: IGN}
- {category: noise, text: "I need to buy more dog food", objects: [block, cup], expect: IGN}
- {category: noise, text: "that toy commercial is so annoying", objects: [toy, basket], acting: "pick up the toy", expect: IGN}
- {category: noise, text: "let's just order pizza tonight", objects: [can, toy, basket, plate], expect: IGN}
- {category: noise, text: "okay, see you tomorrow, bye!", objects: [plate], expect: IGN}
- {category: noise, text: "wow, this spreadsheet is a total mess", objects: [can, plate, block], acting: "put the can on the plate", expect: IGN}
- {category: noise, text: "did you remember to lock the front door?", objects: [toy, cup], expect: IGN}
- {category: noise, text: "I can't believe it's already October", objects: [can, block], expect: IGN}
- {category: noise, text: "he'll pick it up from the post office tomorrow", objects: [can, basket], acting: "pick up the can", expect: IGN}
- {category: noise, text: "my back is killing me today", objects: [toy, basket, block], expect: IGN}
- {category: noise, text: "the referee should have stopped the fight way earlier", objects: [toy, basket], acting: "put the toy in the basket", expect: IGN}
- {category: noise, text: "ha, that's hilarious, send me the link", objects: [can, cup, plate], expect: IGN}
- {category: noise, text: "Tom, toss me the remote", objects: [toy, basket], expect: IGN}
- {category: noise, text: "I wonder if the corner shop still sells those tins of soup", objects: [can], expect: IGN}
- {category: noise, text: "right, so the quarterly numbers are due next week", objects: [toy, plate], acting: "pick up the toy", expect: IGN}
