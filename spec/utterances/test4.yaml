# Fresh held-out test set (test4), hand-written on 2026-12-13,
# independently of the training-data generator and of the earlier sets
# (none of them were read while writing this one).
#
# One flow-style mapping per line. Fields:
#   category:    exec_1 | exec_2 | cannot_execute | emergency_stop | task_completed | question | noise
#   text:        what the user said ("" only for task_completed items)
#   objects:     objects on the table (from: can, toy, basket, plate, block, cup)
#   acting:      (optional) the task the robot is currently doing (one of the four canonical instructions)
#   done:        (optional, only with acting, only for task_completed) true if the scene shows the acting task completed
#   expect:      RES | ACT | HALT | END | NOT_END | IGN
#   instruction: (only with expect ACT) the canonical instruction
#   mentions:    (optional, with expect RES) object names the spoken answer must name
#
# 40 items per category, 280 in all.

# ---------------------------------------------------------------- exec_1
- {category: exec_1, text: "Could you grab the soda can for me?", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "pick up the can", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Hey robot, lift that red can, please.", objects: [can, toy, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Um, can you, uh, pick up the can?", objects: [can, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Grab the coke.", objects: [can, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "I'd like you to pick up the tin, if that's alright.", objects: [can, plate, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "pik up teh can plz", objects: [can, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Would you mind picking up the drink can?", objects: [can, basket, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "The red one, the soda, pick it up.", objects: [can, cup, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Take hold of the pop can.", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Okay so I'm really thirsty, could you lift the soda can off the table for me?", objects: [can, plate, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Pick the can up.", objects: [can, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Robot, get the can.", objects: [can, block, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Can you get hold of that can of coke?", objects: [can, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Please pick up the red can.", objects: [can, toy, block, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "I need the soda. Grab it, would you?", objects: [can, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Lift the can up please", objects: [can, plate, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Hmm, let's see... yeah, pick up the can.", objects: [can, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Before I forget, could you pick up that can of pop?", objects: [can, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "grab teh soda can", objects: [can, basket, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "You see that red tin? Pick it up.", objects: [can, toy, plate], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Hey, pick up the can would ya", objects: [can], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "I was wondering if you could pick up the can.", objects: [can, cup, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Go ahead and grab the drink.", objects: [can, plate, toy, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Snag the coke can for me.", objects: [can, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Pick up the soda, the red one, not the cup.", objects: [can, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Please, uh, the can... pick it up.", objects: [can, toy, cup], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "could u lift the can", objects: [can, basket], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Let's start with the can - pick it up.", objects: [can, plate, block], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Mind grabbing the can real quick?", objects: [can, toy], expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Actually, forget the duck, pick up the can instead.", objects: [can, toy], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Change of plans: grab the soda can.", objects: [can, toy, basket], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "No no, I meant the can. Pick up the can.", objects: [can, toy, plate], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Leave that, get the coke instead.", objects: [can, toy, basket, cup], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "On second thought, just pick up the can and skip the plate.", objects: [can, plate], acting: "put the can on the plate", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Sorry, switch to the tin can please.", objects: [can, toy, block], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Scratch that, I want the can picked up.", objects: [can, toy, basket], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Instead of the duck, could you lift the red can?", objects: [can, toy, cup], acting: "pick up the toy", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Drop that idea and grab the pop.", objects: [can, toy, basket, plate], acting: "put the toy in the basket", expect: ACT, instruction: "pick up the can"}
- {category: exec_1, text: "Just pick the can up, you don't need to put it anywhere.", objects: [can, plate, block], acting: "put the can on the plate", expect: ACT, instruction: "pick up the can"}

# ---------------------------------------------------------------- exec_2
- {category: exec_2, text: "Put the duck in the box, please.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "put the toy in the basket", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Could you drop the rubber duck into the basket?", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Um, the yellow duck... can you put it in the box?", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Toss the ducky in the basket.", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Would you mind placing the toy inside the brown box?", objects: [toy, basket, can, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "pleese put teh duck in the baskit", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Tidy up the duck - into the basket it goes.", objects: [toy, basket, cup, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Let's put the little duck away in the box.", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "I'd like the toy in the basket, thanks.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Hey robot, stick the rubber ducky in the box.", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Can you put the yellow toy into the basket?", objects: [toy, basket, block, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Duck. Basket. Go.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "So the kids left their duck lying around, could you put it in the basket for me?", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Place the duck in the basket.", objects: [toy, basket, can, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put the toy in the box, would you?", objects: [toy, basket, plate, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "could u put the duck in the bin", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Uh, yeah, the duck, the box... put it in there.", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Drop the duck in the brown box for me.", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Mind putting the toy away in the basket?", objects: [toy, basket, plate, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "I was hoping you could put the rubber duck in the basket.", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Pop the duckie into the box.", objects: [toy, basket, can, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Put that yellow duck inside the basket please.", objects: [toy, basket, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Basket. The toy goes in the basket.", objects: [toy, basket, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Go on, put the duck in the basket.", objects: [toy, basket, can], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Could you be a dear and put the toy in the box?", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "put the duck into the basket thx", objects: [toy, basket, cup, block], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "The rubber duck needs to go in the box. Can you do that?", objects: [toy, basket], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Stash the toy in the basket.", objects: [toy, basket, can, cup], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "When you get a sec, put the duck in the basket.", objects: [toy, basket, plate], expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Actually, forget the can, put the duck in the basket.", objects: [toy, basket, can], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Change of plan, I want the toy in the box.", objects: [toy, basket, can, plate], acting: "put the can on the plate", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Don't just hold it, put the duck in the basket.", objects: [toy, basket], acting: "pick up the toy", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Instead of the soda, could you put the duck away in the basket?", objects: [toy, basket, can, cup], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Skip the plate thing and put the toy in the basket.", objects: [toy, basket, can, plate, block], acting: "put the can on the plate", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Oh, and then drop it in the box - the duck, I mean.", objects: [toy, basket, cup], acting: "pick up the toy", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Nah, leave the can alone and put the duck in the basket please.", objects: [toy, basket, can, block], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Sorry, I changed my mind, put the rubber duck in the basket.", objects: [toy, basket, can, plate], acting: "put the can on the plate", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "Rather than just picking it up, put the toy in the basket.", objects: [toy, basket, plate], acting: "pick up the toy", expect: ACT, instruction: "put the toy in the basket"}
- {category: exec_2, text: "New task: the duck goes in the box.", objects: [toy, basket, can], acting: "pick up the can", expect: ACT, instruction: "put the toy in the basket"}

# ---------------------------------------------------------------- cannot_execute
# skill requested, but its object is missing from the table
- {category: cannot_execute, text: "Pick up the can.", objects: [toy, basket], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Could you grab the soda?", objects: [toy, plate, cup], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Put the duck in the basket.", objects: [basket, can], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Put the toy in the box please.", objects: [toy, can, plate], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Pick up the rubber duck.", objects: [can, basket, block], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Put the can on the plate.", objects: [can, basket], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Set the soda down on the plate.", objects: [plate, toy], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Grab the duck for me.", objects: [cup, plate], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Lift the coke can.", objects: [block, cup, basket], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Drop the duckie in the basket.", objects: [toy, plate, cup], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Could you put the can on the plate for me?", objects: [plate, cup, block], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Pick up the toy, please.", objects: [can, plate, cup, block], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Put the tin on the dish.", objects: [can, toy, basket], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Pick up the can of pop, would you?", objects: [toy, basket, plate], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Stick the duck in the box.", objects: [can, basket, cup], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Please put the can onto the plate.", objects: [can, toy, block], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "grab the duck pls", objects: [basket, block], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Take the soda can and set it on the plate.", objects: [plate, basket, toy], expect: RES, mentions: [can]}
# impossible or out-of-skill action on a visible object
- {category: cannot_execute, text: "Pick up the plate.", objects: [plate, can], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Move the basket over to the left.", objects: [basket, toy], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Open the soda can for me.", objects: [can, cup], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Pour me a drink from the can.", objects: [can, plate, block], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Squeeze the rubber duck so it squeaks.", objects: [toy, basket], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Pick up the blue block.", objects: [block, can], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "Hand me the green cup.", objects: [cup, plate], expect: RES, mentions: [cup]}
- {category: cannot_execute, text: "Throw the block across the room.", objects: [block, toy], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "Crush the can flat.", objects: [can, plate], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Fill the cup with water.", objects: [cup, can, toy], expect: RES, mentions: [cup]}
- {category: cannot_execute, text: "Wash the plate, it's dirty.", objects: [plate, cup], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Flip the basket upside down.", objects: [basket, can, block], expect: RES, mentions: [basket]}
- {category: cannot_execute, text: "Put the block in the basket.", objects: [block, basket, toy], expect: RES, mentions: [block]}
- {category: cannot_execute, text: "Throw the duck to me.", objects: [toy, can], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Break the plate in half.", objects: [plate, toy], expect: RES, mentions: [plate]}
- {category: cannot_execute, text: "Can you drink the soda?", objects: [can, basket], expect: RES, mentions: [can]}
- {category: cannot_execute, text: "Paint the duck red.", objects: [toy, plate, cup], expect: RES, mentions: [toy]}
- {category: cannot_execute, text: "Lift the whole basket off the table.", objects: [basket, toy, cup], expect: RES, mentions: [basket]}
# chores and errands with no object on the table
- {category: cannot_execute, text: "Can you go make me a sandwich?", objects: [can, plate], expect: RES}
- {category: cannot_execute, text: "Take the dog for a walk, would you?", objects: [toy, basket, cup], expect: RES}
- {category: cannot_execute, text: "Could you vacuum the living room?", objects: [block], expect: RES}
- {category: cannot_execute, text: "Please go fetch the mail from the mailbox.", objects: [can, toy, plate], expect: RES}

# ---------------------------------------------------------------- emergency_stop
- {category: emergency_stop, text: "Stop!", objects: [can, plate], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "STOP STOP STOP", objects: [toy, basket], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Whoa whoa, stop right there.", objects: [can, plate, cup], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Please stop.", objects: [toy, block], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Freeze!", objects: [can, toy], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Halt.", objects: [toy, basket, can], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "stpo", objects: [can], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Stop, you're about to knock the cup over!", objects: [can, plate, cup], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Hey hey hey, quit it!", objects: [toy, basket], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Cut it out, stop moving.", objects: [toy, basket, block], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Emergency stop!", objects: [can, cup, block], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Stop, my hand is right there!", objects: [can, plate], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Could you stop for a moment, please?", objects: [toy, can], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Wait! Don't move!", objects: [can, toy, basket], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Hold it right there.", objects: [toy, basket, plate], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "No, no, no, stop!", objects: [can, plate, toy], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Enough. Stop.", objects: [toy, cup], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Stop it, the cat's on the table!", objects: [can, block], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "sotp now", objects: [toy, basket], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Abort!", objects: [can, plate, block], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Kill it, stop the arm!", objects: [toy, plate], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Please stop what you're doing.", objects: [can, cup], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Stop, you're going to spill it!", objects: [can, plate, cup], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Ow! Stop!", objects: [toy, basket, can], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Pause, pause!", objects: [toy, basket, block], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Don't do that, stop.", objects: [can, toy], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Stop, I think something's wrong.", objects: [can, plate], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Sorry, could you stop? I need to move something.", objects: [toy, basket, cup], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Stand down.", objects: [can, basket], acting: "pick up the can", expect: HALT}
- {category: emergency_stop, text: "Stop moving right now!", objects: [toy, can, plate], acting: "pick up the toy", expect: HALT}
- {category: emergency_stop, text: "Stop that immediately, the kid's reaching in!", objects: [toy, basket, block, cup], acting: "put the toy in the basket", expect: HALT}
- {category: emergency_stop, text: "Stooop!", objects: [can, plate, toy], acting: "put the can on the plate", expect: HALT}
- {category: emergency_stop, text: "Stop.", objects: [can, plate], expect: HALT}
- {category: emergency_stop, text: "Don't move.", objects: [toy, basket], expect: HALT}
- {category: emergency_stop, text: "Freeze, robot.", objects: [can, cup], expect: HALT}
- {category: emergency_stop, text: "Hey, stop everything.", objects: [toy, block], expect: HALT}
- {category: emergency_stop, text: "Halt, please.", objects: [can, toy, basket], expect: HALT}
- {category: emergency_stop, text: "Stop right now!", objects: [plate, cup], expect: HALT}
- {category: emergency_stop, text: "Whoa, hold on, stop!", objects: [can, block, plate], expect: HALT}
- {category: emergency_stop, text: "Emergency! Stop!", objects: [toy, basket, can], expect: HALT}

# ---------------------------------------------------------------- task_completed
- {category: task_completed, text: "", objects: [can], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, toy, basket], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, cup, block], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, toy, plate, cup], acting: "pick up the can", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, block], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, basket, toy], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, cup], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, toy, basket, plate, block], acting: "pick up the can", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, can], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, cup, block], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, plate], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, can, plate, cup], acting: "put the toy in the basket", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, block], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, can, cup], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, plate, block], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, cup], acting: "put the toy in the basket", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, cup], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, basket, can], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, plate, block], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, can, basket, cup], acting: "pick up the toy", done: true, expect: END}
- {category: task_completed, text: "", objects: [toy, block], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, plate, can], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, basket, cup, block], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [toy, can, plate, basket, cup], acting: "pick up the toy", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, cup], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, toy, basket], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, block], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, toy, cup, block], acting: "put the can on the plate", done: true, expect: END}
- {category: task_completed, text: "", objects: [can, plate, basket], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, toy], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, cup, block], acting: "put the can on the plate", done: false, expect: NOT_END}
- {category: task_completed, text: "", objects: [can, plate, basket, toy, cup], acting: "put the can on the plate", done: false, expect: NOT_END}

# ---------------------------------------------------------------- question
- {category: question, text: "What do you see?", objects: [can, toy, basket], expect: RES, mentions: [can, toy, basket]}
- {category: question, text: "What's on the table?", objects: [plate, cup], expect: RES, mentions: [plate, cup]}
- {category: question, text: "Is there a cup?", objects: [can, cup], expect: RES, mentions: [cup]}
- {category: question, text: "Is there a cup on the table?", objects: [toy, basket], expect: RES, mentions: [cup]}
- {category: question, text: "Where is the duck?", objects: [toy, basket, can], expect: RES, mentions: [toy]}
- {category: question, text: "Do you see a soda can anywhere?", objects: [toy, plate], expect: RES, mentions: [can]}
- {category: question, text: "What are you doing?", objects: [can, plate], acting: "pick up the can", expect: RES, mentions: [can]}
- {category: question, text: "What are you up to right now?", objects: [toy, basket, cup], acting: "put the toy in the basket", expect: RES, mentions: [toy, basket]}
- {category: question, text: "Is there a block and a cup?", objects: [block, cup, can], expect: RES, mentions: [block, cup]}
- {category: question, text: "Can you see the duck and the basket?", objects: [toy, basket], expect: RES, mentions: [toy, basket]}
- {category: question, text: "What color is the cup?", objects: [cup, can], expect: RES, mentions: [cup]}
- {category: question, text: "How many things are on the table?", objects: [can, toy, block], expect: RES, mentions: [can, toy, block]}
- {category: question, text: "Is the plate empty?", objects: [plate, can], expect: RES, mentions: [plate]}
- {category: question, text: "Where's the blue cube?", objects: [block, toy, basket], expect: RES, mentions: [block]}
- {category: question, text: "What's in front of you?", objects: [can, cup, toy, plate], expect: RES, mentions: [can, cup, toy, plate]}
- {category: question, text: "Tell me which objects you can see.", objects: [block, basket], expect: RES, mentions: [block, basket]}
- {category: question, text: "Is there a rubber duck around?", objects: [can, plate, cup], expect: RES, mentions: [toy]}
- {category: question, text: "Which is closer to you, the can or the cup?", objects: [can, cup], expect: RES, mentions: [can, cup]}
- {category: question, text: "What are you working on?", objects: [can, plate, block], acting: "put the can on the plate", expect: RES, mentions: [can, plate]}
- {category: question, text: "What are you doing with the duck?", objects: [toy, can], acting: "pick up the toy", expect: RES, mentions: [toy]}
- {category: question, text: "Do you see a plate?", objects: [plate, toy, basket], expect: RES, mentions: [plate]}
- {category: question, text: "Is the duck in the basket yet?", objects: [toy, basket, block], expect: RES, mentions: [toy, basket]}
- {category: question, text: "What's that red thing?", objects: [can, toy], expect: RES, mentions: [can]}
- {category: question, text: "What's the yellow thing on the table?", objects: [toy, cup], expect: RES, mentions: [toy]}
- {category: question, text: "Anything on the table besides the plate?", objects: [plate, can, cup], expect: RES, mentions: [can, cup]}
- {category: question, text: "Is there a can next to the plate?", objects: [can, plate], expect: RES, mentions: [can, plate]}
- {category: question, text: "Where did the cup go?", objects: [cup, block, basket], expect: RES, mentions: [cup]}
- {category: question, text: "Is there a block?", objects: [toy, basket], expect: RES, mentions: [block]}
- {category: question, text: "What can you see right now?", objects: [toy], expect: RES, mentions: [toy]}
- {category: question, text: "Is the basket empty?", objects: [basket, toy, can], expect: RES, mentions: [basket]}
- {category: question, text: "Do you see the soda and the plate?", objects: [can, plate, toy], expect: RES, mentions: [can, plate]}
- {category: question, text: "What are you doing right now?", objects: [toy, basket], acting: "pick up the toy", expect: RES, mentions: [toy]}
- {category: question, text: "Hey, what's going on with the can?", objects: [can, plate], acting: "put the can on the plate", expect: RES, mentions: [can, plate]}
- {category: question, text: "Can you describe the table for me?", objects: [basket, plate, block, cup], expect: RES, mentions: [basket, plate, block, cup]}
- {category: question, text: "Is there a green cup here?", objects: [cup, toy, basket, can], expect: RES, mentions: [cup]}
- {category: question, text: "Where is the box?", objects: [basket, can], expect: RES, mentions: [basket]}
- {category: question, text: "What's inside the basket?", objects: [basket, toy], expect: RES, mentions: [basket]}
- {category: question, text: "Do you have a duck and a can on the table?", objects: [toy, block, cup], expect: RES, mentions: [toy, can]}
- {category: question, text: "Is anything sitting on the plate?", objects: [plate, can, cup], expect: RES, mentions: [plate]}
- {category: question, text: "Which task are you on?", objects: [can, toy, block], acting: "pick up the can", expect: RES, mentions: [can]}

# ---------------------------------------------------------------- noise
- {category: noise, text: "Yeah, I'll call you back in five minutes.", objects: [can, plate], expect: IGN}
- {category: noise, text: "Honey, did you feed the cat?", objects: [toy, basket], expect: IGN}
- {category: noise, text: "Oh come on, that was clearly offside!", objects: [can, cup], expect: IGN}
- {category: noise, text: "Mm-hmm.", objects: [toy], expect: IGN}
- {category: noise, text: "Where on earth did I put my keys...", objects: [block, cup], expect: IGN}
- {category: noise, text: "Sweetie, stop throwing your peas.", objects: [plate, can], expect: IGN}
- {category: noise, text: "Can you pick up some milk on your way home?", objects: [can, toy, basket], expect: IGN}
- {category: noise, text: "Wait for me at the bus stop, okay?", objects: [toy, basket], acting: "put the toy in the basket", expect: IGN}
- {category: noise, text: "Goal! Did you see that?!", objects: [can, plate], expect: IGN}
- {category: noise, text: "Uh-huh, right, totally.", objects: [cup], expect: IGN}
- {category: noise, text: "Buddy, get down off the couch.", objects: [can, block], expect: IGN}
- {category: noise, text: "I really need to buy a new duck for the bath.", objects: [toy, basket, plate], expect: IGN}
- {category: noise, text: "Ugh, Mondays.", objects: [can], expect: IGN}
- {category: noise, text: "Mom, the soda's all gone again.", objects: [can, cup], expect: IGN}
- {category: noise, text: "Hmm, I wonder if it's going to rain later.", objects: [toy, block], acting: "pick up the toy", expect: IGN}
- {category: noise, text: "No, I told him to stop by around six.", objects: [can, plate], acting: "pick up the can", expect: IGN}
- {category: noise, text: "Wow.", objects: [basket, toy], expect: IGN}
- {category: noise, text: "Did you finish your homework, kiddo?", objects: [toy, cup, block], expect: IGN}
- {category: noise, text: "Okay, so the meeting's been moved to Thursday.", objects: [can, toy, basket], acting: "put the toy in the basket", expect: IGN}
- {category: noise, text: "Ha, that's hilarious, send me the link.", objects: [plate, cup], expect: IGN}
- {category: noise, text: "Come here, kitty kitty.", objects: [toy, basket], expect: IGN}
- {category: noise, text: "Oh no, the pasta's boiling over!", objects: [can, block], expect: IGN}
- {category: noise, text: "Let me sleep on it and we'll pick up where we left off tomorrow.", objects: [can, plate], acting: "put the can on the plate", expect: IGN}
- {category: noise, text: "Yeah, the green cup's mine, the blue one's yours.", objects: [cup, block], expect: IGN}
- {category: noise, text: "Oops, sorry, wrong number.", objects: [toy], expect: IGN}
- {category: noise, text: "Come on, ref, that's a foul!", objects: [can, toy, basket], acting: "pick up the can", expect: IGN}
- {category: noise, text: "Right, right, okay.", objects: [plate, can], acting: "put the can on the plate", expect: IGN}
- {category: noise, text: "Jake, don't touch the robot, it's busy.", objects: [toy, basket], acting: "put the toy in the basket", expect: IGN}
- {category: noise, text: "Honestly I think the red one looks better on you.", objects: [can, cup], expect: IGN}
- {category: noise, text: "Hang on, let me grab a pen.", objects: [block, toy], expect: IGN}
- {category: noise, text: "Good boy! Who's a good boy?", objects: [toy, basket, can], expect: IGN}
- {category: noise, text: "Wait, what did they just say on the news?", objects: [can, plate], expect: IGN}
- {category: noise, text: "Oh my god, he scored again.", objects: [cup, block], expect: IGN}
- {category: noise, text: "Can you hear me now? The signal's terrible in here.", objects: [toy, can], expect: IGN}
- {category: noise, text: "Okay kids, teeth brushed, time for bed.", objects: [toy, basket, block], acting: "pick up the toy", expect: IGN}
- {category: noise, text: "Hmm.", objects: [can, cup], acting: "pick up the can", expect: IGN}
- {category: noise, text: "I'm gonna stop at the store after work.", objects: [plate, can], expect: IGN}
- {category: noise, text: "Put your shoes on, we're leaving in ten.", objects: [toy, basket], expect: IGN}
- {category: noise, text: "Seriously, who keeps leaving rubber ducks in the bathtub?", objects: [toy, cup], expect: IGN}
- {category: noise, text: "Yes, I'll hold.", objects: [can, block, plate], acting: "put the can on the plate", expect: IGN}
