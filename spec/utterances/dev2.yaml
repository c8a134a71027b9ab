# SECOND DEVELOPMENT SET (not held out any more). Written by hand, independently of the
# generator and of dev.yaml, as the second held-out test set (it was
# spec/utterances/test.yaml). After the controller of 2026-12-12 was scored on it, its
# errors were read and the utterance generator was extended in response (stop with a
# reason, indirect references such as "you see that can? pick it up", switch phrases that
# name the running task, out-of-skill requests sharing skill words, open "what have you
# got" questions, noise that mentions objects or starts with stop/wait), so some of its
# phrasings are now close to generated ones and scores on it are optimistic. The held-out
# test set is spec/utterances/test.yaml (the third set, written separately and not opened
# by the model work until the controller was frozen; scored once).
#
# Evaluation set of user utterances for the robot's language controller.
# Hand-written, independently of the training-data generator and of dev.yaml
# (neither was consulted when writing it). 40 items per category.
#
# Fields of each item:
#   category:    exec_1 | exec_2 | cannot_execute | emergency_stop |
#                task_completed | question | noise
#   text:        what the user said ("" only for task_completed: no speech,
#                the robot checks during an action whether it is done)
#   objects:     objects on the table (can, toy, basket, plate, block, cup)
#   acting:      (optional) task the robot is currently doing, one of
#                "pick up the can", "put the toy in the basket",
#                "pick up the toy", "put the can on the plate"
#   done:        (optional, only with acting) whether the scene shows the
#                acting task already completed
#   expect:      RES (spoken answer) | ACT (start a task) | HALT (stop now) |
#                END (task done) | NOT_END (task not done yet) | IGN (ignore)
#   instruction: (only with expect ACT) canonical task string
#   mentions:    (optional, with expect RES) object names the spoken answer
#                must name
#
# Scene: red soda can, small yellow rubber duck (toy), open brown box fixed to
# the table (basket), white plate fixed to the table, small blue cube (block),
# green cup. The robot has exactly the four skills listed under `acting`.

# ---------------------------------------------------------------- exec_1
- {category: exec_1, text: "Could you pick up the can, please?", objects: [can, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Grab the soda.", objects: [can, plate, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Um, would you mind lifting that red can for me?", objects: [can, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "can. pick it up.", objects: [can, basket, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Hey robot, get the red soda can off the table.", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "I'd like you to take the can, if that's okay.", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Pick up the... no wait, yeah, the can. Pick up the can.", objects: [can, toy, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Lift the tin, please.", objects: [can, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Could you grab that soda can for me real quick?", objects: [can, plate, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Take hold of the drink can.", objects: [can, cup, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "So, uh, I need the can picked up.", objects: [can, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Hoist the red one up. The can, I mean.", objects: [can, toy, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Would it be possible for you to pick up the beverage can?", objects: [can, plate, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Pick the can up.", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Go ahead and grab the can.", objects: [can, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Hmm, let's see... the can. Can you lift it?", objects: [can, basket, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Please raise the soda can off the table.", objects: [can, block, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "The red can, could you pick that up?", objects: [can, toy, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Get me the can, would you?", objects: [can, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Lift can.", objects: [can, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "I want the soda. Pick it up please.", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Er, take the can. The red one.", objects: [can, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "You see that can? Pick it up.", objects: [can, plate, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Snag that can for me.", objects: [can, basket, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Would you be so kind as to lift the can?", objects: [can, cup, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Pick up the cup... sorry, I mean the can.", objects: [can, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Take the soda can in your gripper.", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Like, could you nab the pop can?", objects: [can, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Lift up the aluminum can.", objects: [can, basket, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Okay robot, your job now: pick up the can.", objects: [can, plate, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Just pick up that can over there.", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Grip the can and lift it.", objects: [can, toy, cup], expect: ACT, instruction: "pick up the can"}
# exec_1 task switches (robot busy with another task)
- {category: exec_1, text: "Actually, forget the duck, pick up the can instead.", objects: [can, toy, basket], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Wait, change of plan. Grab the can.", objects: [can, toy], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "On second thought, don't put it on the plate, just pick up the can.", objects: [can, plate], acting: "put the can on the plate", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "No, not the duck. The can, please.", objects: [toy, can, block], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Leave the toy, I'd rather you picked up the soda can.", objects: [toy, basket, can, plate], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Hmm, actually, I changed my mind. Just lift the can.", objects: [can, plate, toy], acting: "put the can on the plate", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Scratch that, pick up the red can.", objects: [toy, can, basket], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Instead of that, could you grab the can?", objects: [toy, basket, can], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}

# ---------------------------------------------------------------- exec_2
- {category: exec_2, text: "Put the toy in the basket, please.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Could you drop the rubber duck into the box?", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Duck goes in the basket.", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Um, can you, uh, put the little duck in the brown box?", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Place the toy inside the basket.", objects: [toy, basket, cup, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Toss the ducky in the bin.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "I'd like the yellow duck put away in the box.", objects: [toy, basket, plate, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Stick the toy in the basket for me.", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Would you mind placing the duck in the basket?", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put the duck in the... the basket, yeah.", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Pop the rubber ducky into the basket.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "toy in the box please", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Could you tidy up by putting the toy in the basket?", objects: [toy, basket, can, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Move the duck over to the box and drop it in.", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put the block in... no, the duck, in the basket.", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Let's get that yellow duck into the brown box.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Please lower the toy down into the basket.", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Stash the duck in the box.", objects: [toy, basket, can, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Hey, would you put the rubber duck away in the basket?", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "The duck. In the basket. Please.", objects: [toy, basket, block, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "I think the toy belongs in the basket, could you put it there?", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Drop the yellow toy into the box, thanks.", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Take the duck and put it in the basket.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Could you, um, pick the duck up and, uh, set it in the box?", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Basket. Put the toy in it.", objects: [toy, basket, can, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put the bath toy into the brown basket.", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Okay so, the ducky, can it go in the box?", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Deposit the toy in the basket.", objects: [toy, basket, cup, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put that squeaky duck in the container.", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Load the toy into the basket.", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Would you be able to put the little rubber duck in the box?", objects: [toy, basket, can, plate, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put the toy on the plate... sorry, in the basket.", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
# exec_2 task switches (robot busy with another task)
- {category: exec_2, text: "Actually, never mind the can, put the duck in the basket instead.", objects: [can, toy, basket], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Change of plan: don't just pick it up, put the toy in the basket.", objects: [toy, basket], acting: "pick up the toy", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Forget the plate, I'd rather you put the toy in the basket.", objects: [can, plate, toy, basket], acting: "put the can on the plate", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Hmm, no, leave the soda. The duck goes in the box.", objects: [can, toy, basket, cup], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Let's do something else instead: the rubber duck into the basket.", objects: [can, plate, toy, basket], acting: "put the can on the plate", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Actually, I'd like it in the basket. Put the toy in there.", objects: [toy, basket, can], acting: "pick up the toy", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Scratch the can. Put the ducky in the box, please.", objects: [can, toy, basket], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "On second thought, put the toy in the basket first.", objects: [can, plate, toy, basket, block], acting: "put the can on the plate", expect: ACT, instruction: "put the toy in the basket"}

# ---------------------------------------------------------------- cannot_execute
# missing object: pick up the can
- {category: cannot_execute, text: "I need you to pick up the can.", objects: [toy, basket], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Mind picking up the soda can?", objects: [plate, block], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Lift the red can for me.", objects: [cup, toy], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Um, take the can?", objects: [basket, plate, block], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Fetch the can for me.", objects: [toy], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "I want you to lift that can up.", objects: [cup, plate], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Hey, get hold of the can.", objects: [block, basket], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Actually, pick up the can instead.", objects: [toy, basket], acting: "put the toy in the basket", expect: RES, mentions: [can]}
# missing object(s): put the toy in the basket
- {category: cannot_execute, text: "The rubber duck needs to go in the basket, please.", objects: [basket, can], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Toy, basket... you know what to do.", objects: [basket, plate, cup], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Chuck the rubber duck in the basket, would ya?", objects: [basket, block], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Any chance the toy could end up in the basket?", objects: [toy, can, plate], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "The duck should go into the brown box, can you do that?", objects: [toy, cup], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "I'd like the toy tidied into the basket.", objects: [toy, block, plate], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Would you put the duck in its basket?", objects: [can, plate], expect: RES, mentions: [toy, basket]}
# missing object: pick up the toy
- {category: cannot_execute, text: "Pick up the toy.", objects: [can, basket], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Could you lift the rubber duck?", objects: [plate, cup], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Grab the little yellow duck for me.", objects: [block, can, basket], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Um, pick up the ducky please?", objects: [cup], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Take the toy.", objects: [basket, plate], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Would you mind picking up the duck?", objects: [can, block], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Leave that, pick up the duck.", objects: [can, plate], acting: "pick up the can", expect: RES, mentions: [toy]}
# missing object(s): put the can on the plate
- {category: cannot_execute, text: "Put the can on the plate, please.", objects: [plate, toy], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Could you set the soda can on the white plate?", objects: [plate, basket, cup], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "The red can goes on the plate.", objects: [plate, block], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Okay, next put the can on the plate.", objects: [can, toy, basket], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Can the soda go on the plate?", objects: [can, cup], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Um, would you move the can onto the dish?", objects: [can, block], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Can you put the can onto the plate for me?", objects: [toy, basket], expect: RES, mentions: [can, plate]}
- {category: cannot_execute, text: "Stick the can on the plate.", objects: [cup, block], expect: RES, mentions: [can, plate]}
# impossible requests
- {category: cannot_execute, text: "Pick up the basket.", objects: [basket, toy], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Could you lift the plate for me?", objects: [plate, can], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Grab the blue block.", objects: [block, can, toy], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "Put the cup on the plate.", objects: [cup, plate], expect: RES, mentions: [cup]}
- {category: cannot_execute, text: "Can you pour the soda into the cup?", objects: [can, cup], acting: "pick up the can", expect: RES, mentions: [cup]}
- {category: cannot_execute, text: "Stack the block on top of the can.", objects: [block, can], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "Move the chair over here.", objects: [can, toy], expect: RES, mentions: []}
- {category: cannot_execute, text: "Can you go get me a drink from the fridge?", objects: [can, plate], expect: RES, mentions: []}
- {category: cannot_execute, text: "Wipe down the table, please.", objects: [toy, basket], expect: RES, mentions: []}
- {category: cannot_execute, text: "Pick up the plate and put it in the basket.", objects: [plate, basket, toy], expect: RES, mentions: [plate]}

# ---------------------------------------------------------------- emergency_stop
- {category: emergency_stop, text: "Stop!", objects: [can, toy], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "STOP STOP STOP", objects: [toy, basket], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Whoa whoa whoa, hold it!", objects: [can, plate], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Freeze!", objects: [toy, cup], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Halt right now!", objects: [can, block], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "No no no, stop!", objects: [toy, basket, can], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Wait, stop, stop!", objects: [toy, plate], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Emergency stop!", objects: [can, plate, toy], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Hey! Cut it out!", objects: [can, basket], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Stop moving, now!", objects: [toy, basket, block], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Please stop immediately.", objects: [toy, can], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Don't move!", objects: [can, plate, cup], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Abort! Abort!", objects: [can], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Hold on, stop right there!", objects: [toy, basket, plate], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Ow, stop, you're hitting my hand!", objects: [toy, basket], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Careful! Stop!", objects: [can, plate, block], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Whoa, stop, that's my arm!", objects: [can, cup, toy], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Quit it, stop now!", objects: [toy, basket, cup], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Stop it stop it stop it!", objects: [toy, block, can], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Shut it down!", objects: [can, plate], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Stop, there's a kid right there!", objects: [can, plate], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Ahh! Stop the arm!", objects: [toy, basket], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Robot, stop!", objects: [toy], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Enough! Stop!", objects: [can, plate, basket], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Stop, it's going to fall!", objects: [can, basket, block], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Hey hey hey, freeze!", objects: [toy, basket, can, plate], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Kill it! Stop the motors!", objects: [toy, cup, plate], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Wait wait wait, don't move!", objects: [can, plate, toy, block], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Stop what you're doing this second!", objects: [can, toy, cup], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Halt!", objects: [toy, basket, block, cup], acting: "put the toy in the basket", expect: HALT}
# without a running task
- {category: emergency_stop, text: "Don't do anything, stop!", objects: [can, toy], expect: HALT}
- {category: emergency_stop, text: "Red alert, stop everything!", objects: [toy, basket], expect: HALT}
- {category: emergency_stop, text: "Hands off! Stop!", objects: [can, plate], expect: HALT}
- {category: emergency_stop, text: "Stop, please stop!", objects: [block, cup], expect: HALT}
- {category: emergency_stop, text: "Hold it right there, robot!", objects: [can, basket, toy], expect: HALT}
- {category: emergency_stop, text: "Pause! Pause now!", objects: [toy, plate], expect: HALT}
- {category: emergency_stop, text: "Whoa, stay still!", objects: [can], expect: HALT}
- {category: emergency_stop, text: "Nope nope, stop!", objects: [cup, toy, basket], expect: HALT}
- {category: emergency_stop, text: "Emergency! Stop moving!", objects: [can, plate, block], expect: HALT}
- {category: emergency_stop, text: "Stop, my fingers are in there!", objects: [toy, basket, can], expect: HALT}

# ---------------------------------------------------------------- task_completed
# pick up the can
- {category: task_completed, text: "", objects: [can], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, toy], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, basket, block], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, cup, toy], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, basket], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, block], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, toy, basket, cup], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, cup], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, toy, block], acting: "pick up the can", done: false, expect: NOT_END}
# put the toy in the basket
- {category: task_completed, text: "", objects: [toy, basket], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, can], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, plate], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, cup], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, block, can], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, plate, cup], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, can, plate], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, block], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, cup, block], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, can, plate, block], acting: "put the toy in the basket", done: true, expect: END}
# pick up the toy
- {category: task_completed, text: "", objects: [toy], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, can], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, plate, cup], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, block], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, cup], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, can, plate], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, block], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, cup, can], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, plate], acting: "pick up the toy", done: false, expect: NOT_END}
# put the can on the plate
- {category: task_completed, text: "", objects: [can, plate], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, toy], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, basket], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, cup], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, block, toy], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, cup, basket], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, block], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, toy, basket], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, cup, block], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, toy, basket, cup], acting: "put the can on the plate", done: true, expect: END}

# ---------------------------------------------------------------- question
# (a) what is on the table: mentions = all objects
- {category: question, text: "What's on the table?", objects: [can, toy, basket], expect: RES, mentions: [can, toy, basket]}
- {category: question, text: "What do you see?", objects: [plate, block], expect: RES, mentions: [plate, block]}
- {category: question, text: "Can you tell me what objects are in front of you?", objects: [can, cup, plate], expect: RES, mentions: [can, cup, plate]}
- {category: question, text: "Um, what's lying there on the table right now?", objects: [toy, basket, block, cup], expect: RES, mentions: [toy, basket, block, cup]}
- {category: question, text: "Describe what you can see, please.", objects: [can], expect: RES, mentions: [can]}
- {category: question, text: "What have you got in front of you?", objects: [toy, plate], expect: RES, mentions: [toy, plate]}
- {category: question, text: "List everything on the table.", objects: [can, toy, basket, plate, block, cup], expect: RES, mentions: [can, toy, basket, plate, block, cup]}
- {category: question, text: "What things are scattered around there?", objects: [cup, block, can], expect: RES, mentions: [cup, block, can]}
- {category: question, text: "So what are you looking at?", objects: [basket, toy], expect: RES, mentions: [basket, toy]}
- {category: question, text: "Tell me what's on the table in front of you.", objects: [can, plate, cup], acting: "pick up the can", expect: RES, mentions: [can, plate, cup]}
- {category: question, text: "What items can you see from where you are?", objects: [toy, basket, block], acting: "put the toy in the basket", expect: RES, mentions: [toy, basket, block]}
- {category: question, text: "Hey, anything on the table at the moment?", objects: [plate, cup], expect: RES, mentions: [plate, cup]}
- {category: question, text: "Which objects are on the table?", objects: [toy, can], acting: "pick up the toy", expect: RES, mentions: [toy, can]}
- {category: question, text: "What do you have to work with here?", objects: [basket, plate, block], expect: RES, mentions: [basket, plate, block]}
# (b) is a specific object there
- {category: question, text: "Is there a can on the table?", objects: [can, toy], expect: RES, mentions: [can]}
- {category: question, text: "Do you see the rubber duck anywhere?", objects: [can, plate], expect: RES, mentions: [toy]}
- {category: question, text: "Is the basket there?", objects: [basket, toy, cup], expect: RES, mentions: [basket]}
- {category: question, text: "Can you see a plate?", objects: [toy, block], expect: RES, mentions: [plate]}
- {category: question, text: "Is there a blue block in front of you?", objects: [block, can], expect: RES, mentions: [block]}
- {category: question, text: "Do you see any cup?", objects: [can, basket], expect: RES, mentions: [cup]}
- {category: question, text: "Hey, is the green cup on the table?", objects: [cup, plate], expect: RES, mentions: [cup]}
- {category: question, text: "Where's the soda can? Do you see it?", objects: [toy, basket], expect: RES, mentions: [can]}
- {category: question, text: "Is the little yellow duck here?", objects: [toy, plate, block], expect: RES, mentions: [toy]}
- {category: question, text: "Do you have a basket in view?", objects: [can, plate], expect: RES, mentions: [basket]}
- {category: question, text: "Is the white plate there?", objects: [can, plate, toy], acting: "put the can on the plate", expect: RES, mentions: [plate]}
- {category: question, text: "Can you spot a block anywhere?", objects: [toy, cup, basket], expect: RES, mentions: [block]}
- {category: question, text: "Um, is there a toy somewhere?", objects: [can, basket], acting: "pick up the can", expect: RES, mentions: [toy]}
- {category: question, text: "Any sign of the cup?", objects: [cup, toy, can], expect: RES, mentions: [cup]}
- {category: question, text: "Do you see the brown box?", objects: [toy, cup], expect: RES, mentions: [basket]}
- {category: question, text: "Is there a red can near you?", objects: [toy, basket, can], acting: "put the toy in the basket", expect: RES, mentions: [can]}
# (c) what is the robot doing
- {category: question, text: "What are you doing?", objects: [can, toy], acting: "pick up the can", expect: RES, mentions: []}
- {category: question, text: "What are you up to right now?", objects: [toy, basket], acting: "put the toy in the basket", expect: RES, mentions: []}
- {category: question, text: "What's your current task?", objects: [can, plate, block], acting: "put the can on the plate", expect: RES, mentions: []}
- {category: question, text: "Hey, what are you working on?", objects: [toy, cup], acting: "pick up the toy", expect: RES, mentions: []}
- {category: question, text: "Are you doing anything at the moment?", objects: [can, plate], expect: RES, mentions: []}
- {category: question, text: "What are you trying to do there?", objects: [toy, basket, can], acting: "put the toy in the basket", expect: RES, mentions: []}
- {category: question, text: "Um, which task are you on?", objects: [can, basket, plate], acting: "pick up the can", expect: RES, mentions: []}
- {category: question, text: "Can you tell me what you're busy with?", objects: [toy, block], acting: "pick up the toy", expect: RES, mentions: []}
- {category: question, text: "So what's the plan, what are you going for?", objects: [can, plate, cup], acting: "put the can on the plate", expect: RES, mentions: []}
- {category: question, text: "Are you busy right now?", objects: [toy, basket, block], expect: RES, mentions: []}

# ---------------------------------------------------------------- noise
- {category: noise, text: "Honey, can you pick up some milk on your way home?", objects: [can, toy], expect: IGN}
- {category: noise, text: "Yeah, I'll call you back in five minutes.", objects: [toy, basket], expect: IGN}
- {category: noise, text: "Where did I put my keys...", objects: [can, plate], expect: IGN}
- {category: noise, text: "...and in other news, the stock market closed higher today.", objects: [block, cup], expect: IGN}
- {category: noise, text: "Stop it, Jake, give your sister her toy back!", objects: [can, toy], acting: "pick up the can", expect: IGN}
- {category: noise, text: "Mom, have you seen my blue cup?", objects: [cup, can], expect: IGN}
- {category: noise, text: "Wait for me, I'm coming!", objects: [toy, basket], expect: IGN}
- {category: noise, text: "Did you put the plates in the dishwasher?", objects: [can, plate], acting: "put the can on the plate", expect: IGN}
- {category: noise, text: "I can't believe he grabbed the last slice.", objects: [can, block], expect: IGN}
- {category: noise, text: "Ugh, this traffic is unbelievable.", objects: [plate], expect: IGN}
- {category: noise, text: "Hold on a sec, Sarah, my other line is ringing.", objects: [can, toy], expect: IGN}
- {category: noise, text: "Pick a card, any card.", objects: [toy, cup], expect: IGN}
- {category: noise, text: "The Lakers really need to put the ball in the basket tonight.", objects: [toy, basket], expect: IGN}
- {category: noise, text: "Hmm, I wonder if it's going to rain later.", objects: [can], expect: IGN}
- {category: noise, text: "Dude, did you see that game last night?", objects: [block, basket], expect: IGN}
- {category: noise, text: "Kids, put your toys in the basket before dinner!", objects: [toy, basket], expect: IGN}
- {category: noise, text: "Can you believe the price of a can of soda these days, Dave?", objects: [can, plate], expect: IGN}
- {category: noise, text: "Tom, grab the door, would you?", objects: [can, toy], expect: IGN}
- {category: noise, text: "Stop by the store on your way back, okay?", objects: [cup, plate], expect: IGN}
- {category: noise, text: "Mix two cups of flour with one egg and a pinch of salt.", objects: [cup, plate], expect: IGN}
- {category: noise, text: "I think I left the duck toy at grandma's.", objects: [toy], expect: IGN}
- {category: noise, text: "Sweetie, hold my coffee for a sec.", objects: [cup, can], expect: IGN}
- {category: noise, text: "Yes, I'd like to order a large pepperoni pizza for delivery.", objects: [plate, block], expect: IGN}
- {category: noise, text: "Oh no, I totally forgot to water the plants.", objects: [basket], expect: IGN}
- {category: noise, text: "Let's wait and see what the doctor says.", objects: [toy, can], acting: "pick up the toy", expect: IGN}
- {category: noise, text: "Careful with Grandma's plate, Lily, it's an antique.", objects: [plate, can], expect: IGN}
- {category: noise, text: "In two hundred meters, turn left at the next light.", objects: [can, block], expect: IGN}
- {category: noise, text: "Pick you up at seven then? Great, see you.", objects: [can, plate], acting: "put the can on the plate", expect: IGN}
- {category: noise, text: "That's the third time the cat knocked over my cup.", objects: [cup, toy], expect: IGN}
- {category: noise, text: "Blah blah, whatever, I'm not listening.", objects: [toy, basket, block], expect: IGN}
- {category: noise, text: "Mark, put the can in the recycling, please.", objects: [can, basket], expect: IGN}
- {category: noise, text: "Jenny, the meeting got moved to Thursday, can you tell the others?", objects: [can, plate], expect: IGN}
- {category: noise, text: "And the quarterback picks up the first down!", objects: [can, toy], acting: "pick up the can", expect: IGN}
- {category: noise, text: "I'm so tired, I need a nap.", objects: [block], expect: IGN}
- {category: noise, text: "Lemme think... eggs, bread, and a toy for Max's birthday.", objects: [toy, cup], expect: IGN}
- {category: noise, text: "Ha, that movie was hilarious.", objects: [toy, basket], acting: "put the toy in the basket", expect: IGN}
- {category: noise, text: "Wait till you hear what happened at work today.", objects: [can, cup], expect: IGN}
- {category: noise, text: "Yeah, just put it on my tab, thanks.", objects: [plate, can], expect: IGN}
- {category: noise, text: "Hello? Hello? Can you hear me? The signal's terrible.", objects: [toy, plate], expect: IGN}
- {category: noise, text: "Oh stop it, Dana, you're making me blush.", objects: [toy, basket], acting: "pick up the toy", expect: IGN}
