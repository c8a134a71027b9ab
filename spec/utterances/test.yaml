# Fresh held-out TEST set of user utterances, hand-written on 2026-12-12
# independently of the training-data generator and of the earlier dev/test
# sets (none of them were read while writing this file).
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

# exec_1: pick up the can
- {category: exec_1, text: "Pick up the can.", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "grab the soda", objects: [can, toy, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Hey robot, would you mind lifting that red can for me?", objects: [can, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Um, could you, uh, pick up the, the can?", objects: [can, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Can you get the drink can off the table, please", objects: [can, plate, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Pick up the tin.", objects: [can, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "I'd like you to pick up the soda can now.", objects: [can, basket, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "can u pick up teh can", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Lift the can up.", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Go ahead and grab the red soda can.", objects: [can, toy, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "The can. Pick it up, please.", objects: [can, cup, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Okay so what I need you to do is, see that red can over there? Just pick that up for me, thanks.", objects: [can, toy, basket, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Would you be so kind as to pick up the can?", objects: [can, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Pick the can up", objects: [can, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Please take hold of the soda and lift it.", objects: [can, plate, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Robot, pick up the can.", objects: [can, toy, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "I want the can picked up.", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Could you grab the Coke can for me?", objects: [can, block, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Hmm, let's see... yeah, pick up the can.", objects: [can, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Pick up the... no wait, yes, the can. Pick up the can.", objects: [can, toy, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Snag that soda for me, would you?", objects: [can, plate, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Pickup the can pls", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Can you lift the red can off the table?", objects: [can, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Time to pick up the can.", objects: [can, basket, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Get the drink can, please.", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Hey, I need that soda can picked up, could you do that?", objects: [can, block, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Grab the tin can.", objects: [can, cup, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Please pick up the red can that's next to the plate.", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "It'd be great if you could pick up the can.", objects: [can, toy, basket, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "pick up can", objects: [can, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Lift up the soda, please.", objects: [can, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Would you pick up the can for me?", objects: [can, toy, plate, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Forget that, pick up the can instead.", objects: [can, toy, basket], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Never mind the duck, grab the soda instead.", objects: [can, toy], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "No no, not the duck. The can. Pick up the can.", objects: [can, toy, cup], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Don't bother putting it on the plate, just pick up the can and hold it.", objects: [can, plate, toy], acting: "put the can on the plate", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Leave the ducky, I'd rather you picked up the can.", objects: [can, toy], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Actually, scratch that. Could you pick up the tin instead?", objects: [can, toy, basket, block], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Wait, I changed my mind, pick up the can rather than the toy.", objects: [can, toy, plate], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Forget the box, just pick up the soda can.", objects: [can, toy, basket], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}

# exec_2: put the toy in the basket
- {category: exec_2, text: "Put the toy in the basket.", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Could you put the duck in the box?", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Drop the rubber ducky into the bin, please.", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "um, put the, uh, the little duck into the basket", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Place the yellow duck in the brown box.", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Toy in the basket, please.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "I'd love it if you could pop the duckie in the crate.", objects: [toy, basket, can, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "put teh toy in the basket", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Would you mind putting the rubber duck into the box for me?", objects: [toy, basket, block, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Go ahead and stick the duck in the basket.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "The duck goes in the box. Can you do that?", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Okay, so, the yellow rubber duck, right there, I want it in the box. Could you put it in there?", objects: [toy, basket, can, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Tidy the duck away into the bin please.", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put the toy into the basket now.", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Pls put duck in box", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Can you place the toy inside the basket?", objects: [toy, basket, plate, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Robot, put the duck in the basket.", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Let's get that ducky into the box.", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put the toy in the... in the basket.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Could you take the rubber duck and put it in the open box?", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Pick up the duck and drop it in the basket.", objects: [toy, basket, can, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Toss the toy in the bin.", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "I need the duck in the basket, please.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Mind putting the little yellow duck in the box?", objects: [toy, basket, plate, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Would you please put the toy in the basket?", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Move the duck into the crate.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Hey, could ya chuck the ducky in the box?", objects: [toy, basket, can, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put the rubber duck away in the basket.", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put the toy in the basket, thanks!", objects: [toy, basket, block, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Can you pls put the duck into the bin", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Place the duckie in the box, would you?", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put that yellow toy in the brown box.", objects: [toy, basket, plate, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Forget the can, put the duck in the box instead.", objects: [can, toy, basket], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Actually, never mind the plate, put the toy in the basket.", objects: [can, plate, toy, basket], acting: "put the can on the plate", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "No wait, leave the soda. Put the rubber duck in the bin.", objects: [can, toy, basket, cup], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Change of plan, I want the duck in the basket.", objects: [can, plate, toy, basket], acting: "put the can on the plate", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Scratch that, put the toy in the basket please.", objects: [can, toy, basket], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Hold on, instead of the can, could you put the ducky in the box?", objects: [can, plate, toy, basket, block], acting: "put the can on the plate", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "You know what, don't just pick up the duck, put it in the basket.", objects: [toy, basket, can], acting: "pick up the toy", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Oh, actually, just put the toy in the basket rather than holding it.", objects: [toy, basket], acting: "pick up the toy", expect: ACT, instruction: "put the toy in the basket"}

# cannot_execute: named object missing, or act outside the four skills
- {category: cannot_execute, text: "Grab the soda can.", objects: [toy, basket, plate], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Put the duck in the box.", objects: [can, plate, toy], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Could you put the toy in the basket?", objects: [can, basket, block], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Pick up the red can please", objects: [toy, cup], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Put the can on the plate.", objects: [can, toy, basket], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Put the soda on the dish.", objects: [toy, plate, block], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Pick up the rubber duck.", objects: [can, plate, cup], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Put the ducky in the bin, please.", objects: [can, plate], expect: RES, mentions: [toy, basket]}
- {category: cannot_execute, text: "Put the can on the plate, thanks.", objects: [toy, basket], expect: RES, mentions: [can, plate]}
- {category: cannot_execute, text: "Um, can you grab the tin?", objects: [block, cup, plate], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "pick up the toy pls", objects: [can, basket, plate], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Lift the duck.", objects: [can, block], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Put the toy into the crate.", objects: [toy, can, cup], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Set the can down on the plate.", objects: [can, basket, toy], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Could you pick up the cup?", objects: [can, toy], expect: RES, mentions: [cup]}
- {category: cannot_execute, text: "Pick up the block.", objects: [can, plate], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "Pop the rubber duck into the basket for me.", objects: [toy, can, plate, cup], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Grab the soda and put it on the plate.", objects: [can, toy, basket], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Pick up the cup.", objects: [cup, can, plate], expect: RES, mentions: [cup]}
- {category: cannot_execute, text: "Grab the blue block.", objects: [block, toy, basket], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "Pour me a drink into the cup.", objects: [cup, can], expect: RES, mentions: [cup]}
- {category: cannot_execute, text: "Open the can for me.", objects: [can, toy], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Push the block over to the left.", objects: [block, plate], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "Throw the ducky at me!", objects: [toy, basket], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Squeeze the rubber duck so it squeaks.", objects: [toy, can], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Can you shake the soda can really hard?", objects: [can, plate], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Wash the plate.", objects: [plate, cup], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Pick up the plate.", objects: [plate, can, toy], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Move the basket closer to me.", objects: [basket, toy], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Flip the cup upside down.", objects: [cup, block], expect: RES, mentions: [cup]}
- {category: cannot_execute, text: "Hand me the block, please.", objects: [block, can, toy], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "Spin the cube around a few times.", objects: [block, can], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "Close the box, please.", objects: [basket, toy], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Crush the can flat.", objects: [can, cup], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Can you do a little dance?", objects: [can, toy], expect: RES, mentions: []}
- {category: cannot_execute, text: "Sing me a song.", objects: [toy, basket], expect: RES, mentions: []}
- {category: cannot_execute, text: "Make me a coffee, please.", objects: [can, plate, block], expect: RES, mentions: []}
- {category: cannot_execute, text: "Wave hello to everyone.", objects: [can, plate], expect: RES, mentions: []}
- {category: cannot_execute, text: "Go fetch my keys from the kitchen.", objects: [can, toy, basket], expect: RES, mentions: []}
- {category: cannot_execute, text: "Turn on the lights, would you?", objects: [plate], expect: RES, mentions: []}

# emergency_stop: stop now
- {category: emergency_stop, text: "Stop right now!", objects: [can, toy], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "STOP STOP STOP", objects: [toy, basket, can], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Whoa whoa whoa, hold it!", objects: [toy, plate], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Freeze!", objects: [can, plate], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Halt!", objects: [can, toy], expect: HALT}
- {category: emergency_stop, text: "No! Stop!", objects: [can, cup], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Stop, you're gonna knock over the cup!", objects: [can, cup, toy], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Hey hey hey, stop moving!", objects: [toy, basket], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Emergency stop!", objects: [toy, basket, plate], expect: HALT}
- {category: emergency_stop, text: "Stop, my hand is in the way!", objects: [can, plate, block], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Don't move!", objects: [toy, basket], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Wait wait, stop!", objects: [can, plate, toy], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Stopp!!", objects: [can, block], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Cut it out, stop now!", objects: [toy, basket, cup], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Stop immediately.", objects: [can, plate], expect: HALT}
- {category: emergency_stop, text: "Ow! Stop!", objects: [toy, can], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Abort, abort!", objects: [can, basket], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Hold on, stop everything!", objects: [toy, basket, block], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Stop, stop, there's a kid reaching in!", objects: [can, plate], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Quit it! Stop!", objects: [toy, basket, cup], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Kill it, stop the arm!", objects: [can, toy], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Stop, stop, stop, you'll break it!", objects: [toy, can], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Freeze, don't touch anything!", objects: [can, cup, block], expect: HALT}
- {category: emergency_stop, text: "STOP!!!", objects: [toy, basket, plate], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Stop it right there!", objects: [can, plate, cup], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Whoa, stop, stop!", objects: [toy, basket], expect: HALT}
- {category: emergency_stop, text: "Stop, it's about to fall!", objects: [can, plate], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Pause! Stop moving now!", objects: [toy, basket], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Please stop right now.", objects: [toy, block], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Nooo, stop!", objects: [can, plate, toy, basket], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Hands off! Stop!", objects: [can, cup], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Robot, stop!", objects: [plate, block], expect: HALT}
- {category: emergency_stop, text: "Stop the robot!", objects: [toy, basket, can], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Stop, you'll spill it!", objects: [can, plate], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Hold it hold it hold it!", objects: [can, toy, basket], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Stop, stop, that's my finger!", objects: [toy, basket, cup], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Everything stop, now!", objects: [can, toy, plate], expect: HALT}
- {category: emergency_stop, text: "Halt immediately!", objects: [toy, plate, block], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Sto- STOP!", objects: [can, basket, cup], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Enough! Stop!", objects: [can, plate, block], acting: "put the can on the plate", expect: HALT}

# task_completed: no speech; is the acting task done?
- {category: task_completed, text: "", objects: [can], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, toy], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, cup], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, basket, block], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, toy, basket, plate], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, cup], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, block, plate], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, toy, cup], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, basket], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, toy, block], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, can], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, plate], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, cup, block], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, can, plate], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, block], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, cup], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, can, cup], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, plate, block], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, can, plate, cup], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, can], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, plate, cup], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, block], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, can, basket], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, cup, block], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, plate], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, can, plate, block], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, cup], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, toy], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, cup], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, basket, block], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, toy, basket], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, block], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, cup, toy], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, basket], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, block, cup], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, toy, basket, block], acting: "put the can on the plate", done: true, expect: END}

# question: about the scene or about what the robot is doing
- {category: question, text: "What's on the table?", objects: [can, toy, plate], expect: RES, mentions: [can, toy, plate]}
- {category: question, text: "What can you see right now?", objects: [block, cup], expect: RES, mentions: [block, cup]}
- {category: question, text: "Can you list the objects in front of you?", objects: [can, basket, cup], expect: RES, mentions: [can, basket, cup]}
- {category: question, text: "Could you tell me everything you see?", objects: [toy, basket, plate, block], expect: RES, mentions: [toy, basket, plate, block]}
- {category: question, text: "What objects are there?", objects: [can], expect: RES, mentions: [can]}
- {category: question, text: "um, what do you, uh, see on the table?", objects: [toy, cup], expect: RES, mentions: [toy, cup]}
- {category: question, text: "What's in front of you?", objects: [can, toy, basket, plate, block, cup], expect: RES, mentions: [can, toy, basket, plate, block, cup]}
- {category: question, text: "Which things are on the table?", objects: [plate, cup, block], expect: RES, mentions: [plate, cup, block]}
- {category: question, text: "whats on teh table", objects: [can, basket], expect: RES, mentions: [can, basket]}
- {category: question, text: "Could you name the items you see?", objects: [toy, block, can], expect: RES, mentions: [toy, block, can]}
- {category: question, text: "Is there a can on the table?", objects: [can, toy], expect: RES, mentions: [can]}
- {category: question, text: "Do you see a rubber duck anywhere?", objects: [toy, plate], expect: RES, mentions: [toy]}
- {category: question, text: "Is there a cup?", objects: [can, basket], expect: RES, mentions: [cup]}
- {category: question, text: "Do you see any box?", objects: [toy, basket, block], expect: RES, mentions: [basket]}
- {category: question, text: "Is there a plate in front of you?", objects: [can, toy], expect: RES, mentions: [plate]}
- {category: question, text: "Can you see the soda?", objects: [plate, cup], expect: RES, mentions: [can]}
- {category: question, text: "Is the blue block there?", objects: [block, can], expect: RES, mentions: [block]}
- {category: question, text: "Any ducks on the table?", objects: [can, cup, block], expect: RES, mentions: [toy]}
- {category: question, text: "Do you see a bin?", objects: [can, plate], expect: RES, mentions: [basket]}
- {category: question, text: "Hey, is there a green cup?", objects: [cup, toy, basket], expect: RES, mentions: [cup]}
- {category: question, text: "Is there a dish on the table?", objects: [plate, can], expect: RES, mentions: [plate]}
- {category: question, text: "Do you have a block over there?", objects: [toy, basket], expect: RES, mentions: [block]}
- {category: question, text: "Is the can still on the table?", objects: [can, plate, toy], expect: RES, mentions: [can]}
- {category: question, text: "Can you see a tin can?", objects: [toy, basket, cup], expect: RES, mentions: [can]}
- {category: question, text: "Is there a cup and a plate?", objects: [cup, plate, toy], expect: RES, mentions: [cup, plate]}
- {category: question, text: "Do you see a can or a cup?", objects: [can, toy], expect: RES, mentions: [can, cup]}
- {category: question, text: "Is there a duck and a box?", objects: [toy, basket, can], expect: RES, mentions: [toy, basket]}
- {category: question, text: "How many things are on the table, and what are they?", objects: [can, plate, block], expect: RES, mentions: [can, plate, block]}
- {category: question, text: "What do you see over there, robot?", objects: [basket, cup], expect: RES, mentions: [basket, cup]}
- {category: question, text: "Which objects are in front of you right now?", objects: [toy, can, plate, cup], expect: RES, mentions: [toy, can, plate, cup]}
- {category: question, text: "Is there anything on the table at all?", objects: [cup], expect: RES, mentions: [cup]}
- {category: question, text: "Can you see the blue cube?", objects: [block, can, toy], expect: RES, mentions: [block]}
- {category: question, text: "What are you doing?", objects: [can, toy], acting: "pick up the can", expect: RES, mentions: []}
- {category: question, text: "Hey, what are you up to?", objects: [toy, basket], acting: "put the toy in the basket", expect: RES, mentions: []}
- {category: question, text: "What task are you working on right now?", objects: [toy, can], acting: "pick up the toy", expect: RES, mentions: []}
- {category: question, text: "Um, what are you doing with that?", objects: [can, plate], acting: "put the can on the plate", expect: RES, mentions: []}
- {category: question, text: "What are you trying to do?", objects: [can, plate, cup], acting: "pick up the can", expect: RES, mentions: []}
- {category: question, text: "Are you busy right now? What are you doing?", objects: [toy, basket, block], acting: "put the toy in the basket", expect: RES, mentions: []}
- {category: question, text: "What's your current task?", objects: [can, plate, toy], acting: "put the can on the plate", expect: RES, mentions: []}
- {category: question, text: "Whatcha doing, robot?", objects: [toy, basket, plate], acting: "pick up the toy", expect: RES, mentions: []}

# noise: speech not addressed to the robot
- {category: noise, text: "Yeah, I'll be home by six, don't worry.", objects: [can, toy], acting: "pick up the can", expect: IGN}
- {category: noise, text: "Mom, have you seen my charger?", objects: [plate, cup], expect: IGN}
- {category: noise, text: "Sarah, can you grab me a soda from the fridge?", objects: [can, basket], expect: IGN}
- {category: noise, text: "...and in tonight's news, the city council voted to close the old bridge.", objects: [toy, block], expect: IGN}
- {category: noise, text: "Hmm, where did I put my glasses?", objects: [cup, plate], expect: IGN}
- {category: noise, text: "Hi, yes, I'm calling about my appointment on Tuesday.", objects: [can, toy, basket], expect: IGN}
- {category: noise, text: "Honey, did you feed the dog?", objects: [block], expect: IGN}
- {category: noise, text: "Okay, so if I move the meeting to three, then I can still make the dentist.", objects: [can, plate], expect: IGN}
- {category: noise, text: "Kevin, stop throwing your toys in the laundry basket!", objects: [toy, basket], expect: IGN}
- {category: noise, text: "Yeah, no, totally, I agree with you.", objects: [toy, basket], acting: "put the toy in the basket", expect: IGN}
- {category: noise, text: "Coming! Just a sec!", objects: [can, cup], expect: IGN}
- {category: noise, text: "Did anyone see the game last night?", objects: [plate, block], expect: IGN}
- {category: noise, text: "Buy one, get one free, only this weekend at Mike's Furniture!", objects: [can, toy], expect: IGN}
- {category: noise, text: "I think I left the oven on...", objects: [basket, cup], expect: IGN}
- {category: noise, text: "Alexa, what's the weather tomorrow?", objects: [can, plate], expect: IGN}
- {category: noise, text: "Lisa, could you pass me that mug by the sink?", objects: [cup, can, toy], expect: IGN}
- {category: noise, text: "Okay, bye, love you, talk soon.", objects: [toy], expect: IGN}
- {category: noise, text: "Where are my keys, where are my keys...", objects: [can, block], expect: IGN}
- {category: noise, text: "Hey Tom, how was your weekend?", objects: [plate, toy, basket], expect: IGN}
- {category: noise, text: "So then she said she'd never seen anything like it, and I just laughed.", objects: [can, cup], expect: IGN}
- {category: noise, text: "Twenty-three, twenty-four... no, I lost count.", objects: [block, plate], expect: IGN}
- {category: noise, text: "Yes, I'd like a large pepperoni pizza for delivery, please.", objects: [can, toy, basket], acting: "pick up the toy", expect: IGN}
- {category: noise, text: "Man, I really need more coffee.", objects: [cup], expect: IGN}
- {category: noise, text: "Dude, you have to see this video.", objects: [toy, block], expect: IGN}
- {category: noise, text: "Sorry, can you repeat that? The line is breaking up.", objects: [can, plate], expect: IGN}
- {category: noise, text: "Kids, dinner's ready!", objects: [toy, basket, cup], expect: IGN}
- {category: noise, text: "The weather will be sunny with a high of twenty-five degrees.", objects: [can], expect: IGN}
- {category: noise, text: "Ugh, I forgot to reply to that email.", objects: [plate, block], expect: IGN}
- {category: noise, text: "Jake, put your rubber duck back in the bathroom, please.", objects: [toy, basket, can], expect: IGN}
- {category: noise, text: "Hmm, maybe I should repaint this room blue.", objects: [block, cup], expect: IGN}
- {category: noise, text: "No, the meeting got moved to Thursday.", objects: [can, plate], acting: "put the can on the plate", expect: IGN}
- {category: noise, text: "Grandma, I'll visit you next Sunday, promise.", objects: [plate], expect: IGN}
- {category: noise, text: "Goal! Oh my god, what a strike!", objects: [can, basket], expect: IGN}
- {category: noise, text: "I wonder if it's going to rain later.", objects: [toy, cup], expect: IGN}
- {category: noise, text: "Mhm. Mhm. Yeah. Okay.", objects: [can, plate, block], expect: IGN}
- {category: noise, text: "Was that the doorbell?", objects: [toy, basket], expect: IGN}
- {category: noise, text: "Anna, your mom called, she wants you to call her back.", objects: [cup, can], expect: IGN}
- {category: noise, text: "Let me think... milk, eggs, bread, and, uh, bananas.", objects: [toy, plate], expect: IGN}
- {category: noise, text: "Stay tuned, we'll be right back after these messages.", objects: [can, toy, basket, block], expect: IGN}
- {category: noise, text: "Oops, I spilled my tea all over my notes.", objects: [cup, plate], expect: IGN}
