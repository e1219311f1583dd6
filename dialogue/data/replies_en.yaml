# What the robot says. Each key is one situation; one of its variants is chosen by a seeded
# random generator, so a session is varied but the same seed replays it word for word.
# Placeholders: {label}, {guess}, {labels}, {count}.
learned_new:
  - "OK, this is {a_label}. I'll remember it."
  - "Got it: {label}. That's a new one for me."
  - "Nice to meet you, {label}. I'll remember it."
learned_more:
  - "OK, another view of {label}."
  - "Thanks, I've learned more about {label}."
  - "Got it, {label} again."
ask_for_view:
  - "I can't see which object you mean. Show me or point at it."
  - "Which object? Please show me or point at it."
ask_for_named_view:
  - "I still can't see the {label}. Please show it to me or point at it."
wait_view:
  - "Show me the {label}."
  - "OK, {a_label}. Show it to me."
wait_view_query:
  - "Show me which one you mean."
ask_turn:
  - "Could you turn it a little, so I see another side?"
  - "Can you show me another side of it?"
ask_if_side:
  - "Is this the {label} from another side?"
  - "Is that still the {label}?"
learned_side:
  - "Thanks, another side of the {label}."
  - "Got it, more of the {label}."
dropped_pending:
  - "I'll leave the {label} for now."
ask_name_back:
  - "{a_label}? Is that what it's called?"
  - "Is it really called {a_label}?"
answer_unsure_two:
  - "I think it's {a_label}, but it could be {a_guess}. Am I right?"
  - "{a_label} or {a_guess}? I think {a_label}. Am I right?"
name_not_taken:
  - "OK, I won't learn that."
undone:
  - "OK, I've taken that back: no {label}."
undone_views:
  - "OK, I've taken back the views I just learned of the {label}; I still know it."
undone_rename:
  - "OK, I've taken that back: the {old} is the {label} again."
ask_undo:
  - "Shall I take back the {label}?"
  - "Do you want me to take back the {label}?"
kept_last:
  - "OK, I'll keep it."
  - "All right, it stays."
guess_gone:
  - "The {label} has just been forgotten, so I won't learn that. Show me again and tell me what it is."
negated:
  - "OK, I won't."
  - "All right, I won't."
nothing_to_undo:
  - "There's nothing to undo."
cannot_undo_forget:
  - "Sorry, I can't bring back the {label} once it's forgotten. Show it to me again and tell me what it is."
cannot_undo:
  - "Sorry, I can't take back the last {label} any more."
praise:
  - "Thank you! Show me something else."
  - "Thanks, I'm learning."
how_are_you:
  - "I'm fine, thanks, and ready to learn. Show me something."
  - "Good, thanks! What shall we learn?"
help:
  - "I'm a robot that learns objects. Show me something and say \"this is a ...\", or ask \"what is this?\"."
chatter:
  - "Mm-hm."
  - "I see."
ask_which:
  - "I see several objects. Which one? Point at it or show me."
  - "There are a few things here. Please point at the one you mean or show it to me."
gave_up_view:
  - "I still can't see it, so I'll leave it for now."
  - "Never mind, we can try again later."
answer:
  - "This is {a_label}."
  - "It's {a_label}."
  - "That's {a_label}."
answer_unsure:
  - "I think it's {a_label}. Am I right?"
  - "Is it {a_label}? I'm not sure."
  - "Maybe {a_label}? Am I right?"
unknown:
  - "I don't know this one. What is it?"
  - "I haven't seen this before. What is it?"
empty_memory:
  - "I don't know any objects yet. What is it?"
verify_yes:
  - "Yes, it's {a_label}."
  - "Yes, that's {a_label}."
verify_no:
  - "No, I think it's {a_guess}."
  - "I don't think so. It looks like {a_guess} to me."
verify_unsure:
  - "I'm not sure. I think it's {a_guess}. Am I right?"
confirmed_learned:
  - "Great, I'll remember that it's {a_label}."
  - "Thanks! So it's {a_label}."
corrected_relabel:
  - "Sorry. It's {a_label}, then; I've fixed it."
  - "Oops. {label}, I've corrected that."
corrected_learned:
  - "Thanks, I've learned that this is {a_label}."
  - "I see, it's {a_label}. I'll remember."
ask_label_unfinished:
  - "A what? Tell me its name."
  - "Sorry, a what? What is it called?"
ask_label:
  - "What is it, then?"
  - "Oh. What is it?"
nothing_to_correct:
  - "Sorry, what should I correct? Show me the object and tell me what it is."
acknowledged:
  - "OK."
  - "Alright."
stopped_waiting:
  - "OK, never mind."
  - "All right, another time."
denied_nothing:
  - "OK, sorry."
forgot:
  - "OK, I've forgotten {label}."
  - "Done, {label} is gone from my memory."
heard_unsure:
  - "Did I hear that right: {a_label}?"
  - "Sorry, was that {a_label}?"
heard_unsure_again:
  - "Sorry, I'm not sure I heard that. Could you say it again?"
  - "Sorry, could you say that again?"
forget_unsure:
  - "I'm not sure I heard that. To forget {label}, please say it again."
forget_unknown:
  - "I don't know anything called {label}."
renamed:
  - "OK, from now on the {old} is {a_label}."
  - "Done: I'll call the {old} {a_label}."
swapped:
  - "Sorry, I had them the wrong way round: this one is {a_label}, and the other one is the {old}."
  - "Oops, I mixed them up. Fixed: this is {a_label}, and the other one is the {old}."
ask_merge:
  - "I already know {a_label}. Shall I put the {old} together with it, as one object?"
rename_unknown:
  - "I don't know anything called {label}, so I can't rename it."
list_empty:
  - "I don't know any objects yet."
list_some:
  - "I know {count} objects: {labels}."
  - "So far I've learned {count}: {labels}."
list_one:
  - "I know one object: {labels}."
# A name asked about ("do you know the mug?", "what is a mug?", "where is the mug?")
list_known:
  - "Yes, I know the {label}."
list_unknown:
  - "No, I don't know {a_label} yet. Show me one and tell me its name."
list_known_where:
  - "I know the {label}, but I can't go and look for it. Hold something up and I'll tell you if it's the {label}."
list_unknown_where:
  - "I don't know {a_label} yet, so I couldn't tell you. Show me one and tell me its name."
greeting:
  - "Hello! Show me something and tell me what it is."
  - "Hi! What shall we learn today?"
thanks:
  - "You're welcome."
  - "My pleasure."
goodbye:
  - "Goodbye!"
  - "See you later."
other:
  - "Sorry, I didn't get that. You can say \"this is a ...\" or ask \"what is this?\"."
  - "I'm not sure what you mean. Show me an object and tell me its name."
bad_input:
  - "Sorry, I couldn't use that: {problem}"
memory_unavailable:
  - "I can't learn that right now: my shared memory is out of reach. I can still tell you what I know."
# a view shown silently after "another side?", then words naming a new object: which is it?
side_or_new:
  - "Wait: is this still the {label}?"
  - "Just to be sure: is this the {label} again?"
side_then_wait:
  - "OK, another side of the {label}. Now show me the {new}."
  - "Got it, more of the {label}. Where is the {new}?"
memory_refused:
  - "I can't change my memory: {problem}"
# two names said before either object was shown, then a view: which one is it?
ask_which_name:
  - "Is this the {label} or the {new}?"
learned_then_wait:
  - "Got it: {label}. Now show me the {new}."
