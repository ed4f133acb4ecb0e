author: b
notes: Hand-written answers in many typed voices (curt, polite, non-native, typo-laden), about a third plain yes/no, a third negations/corrections/contradictions, a third picks/hedges/non-answers; pure
  off-topic replies and answers naming another category are labelled ask_again, 'I don't know'-style replies unsure.
items:
- id: b-001
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Is the banana to the left of the bowl?
  about: [banana_1]
  answer: 'yes'
  meant: [banana_1]
- id: b-002
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: false
  question: Is it the apple on your right side of the table?
  about: [apple_3]
  answer: yep
  meant: [apple_3]
- id: b-003
  category: cup
  candidates: [cup_1, cup_2]
  names_said: false
  question: Is the cup in front of the bowl?
  about: [cup_2]
  answer: 'no'
  meant: [cup_1]
- id: b-004
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is it the mug closer to you?
  about: [mug_2]
  answer: Nope.
  meant: [mug_1, mug_3]
- id: b-005
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: Is the orange behind the bowl?
  about: [orange_1]
  answer: yes please
  meant: [orange_1]
- id: b-006
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3]
  names_said: false
  question: Is the bottle close to the box?
  about: [bottle_1]
  answer: Yes, it is.
  meant: [bottle_1]
- id: b-007
  category: box
  candidates: [box_1, box_2]
  names_said: false
  question: Is the box to the right of the bottle?
  about: [box_2]
  answer: no it isnt
  meant: [box_1]
- id: b-008
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: false
  question: Is it the carrot farther from you?
  about: [carrot_3]
  answer: um yes
  meant: [carrot_3]
- id: b-009
  category: bowl
  candidates: [bowl_1, bowl_2]
  names_said: false
  question: Is the bowl to the left of the cup?
  about: [bowl_1]
  answer: uh, no
  meant: [bowl_2]
- id: b-010
  category: banana
  candidates: [banana_1, banana_2, banana_3]
  names_said: false
  question: Is it the second banana from your left?
  about: [banana_2]
  answer: yeah
  meant: [banana_2]
- id: b-011
  category: apple
  candidates: [apple_1, apple_2]
  names_said: false
  question: Is it the apple more to your left?
  about: [apple_1]
  answer: Yes indeed.
  meant: [apple_1]
- id: b-012
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: Is it one of the two cups on your left?
  about: [cup_1, cup_2]
  answer: yes yes
  meant: [cup_1, cup_2]
- id: b-013
  category: mug
  candidates: [mug_1, mug_2]
  names_said: false
  question: Just to be sure, do you mean the mug to the left of the bowl?
  about: [mug_1]
  answer: Correct.
  meant: [mug_1]
- id: b-014
  category: orange
  candidates: [orange_1, orange_2, orange_3]
  names_said: false
  question: So it is the orange closer to you, right?
  about: [orange_1]
  answer: right
  meant: [orange_1]
- id: b-015
  category: bottle
  candidates: [bottle_1, bottle_2]
  names_said: false
  question: I will take the bottle next to the cup. Is that right?
  about: [bottle_2]
  answer: yes that's right
  meant: [bottle_2]
- id: b-016
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: Is it the box furthest to your right?
  about: [box_3]
  answer: 'NO'
  meant: [box_1, box_2]
- id: b-017
  category: carrot
  candidates: [carrot_1, carrot_2]
  names_said: false
  question: Is the carrot in front of the plate?
  about: [carrot_1]
  answer: no, it's not
  meant: [carrot_2]
- id: b-018
  category: banana
  candidates: [banana_1, banana_2, banana_3, banana_4]
  names_said: false
  question: Is it the banana closest to you?
  about: [banana_3]
  answer: nope
  meant: [banana_1, banana_2, banana_4]
- id: b-019
  category: apple
  candidates: [apple_1, apple_2, apple_3, apple_4]
  names_said: false
  question: Is it the second apple from your left?
  about: [apple_2]
  answer: yes!
  meant: [apple_2]
- id: b-020
  category: cup
  candidates: [cup_1, cup_2]
  names_said: false
  question: Is it the cup on your left side of the table?
  about: [cup_1]
  answer: yse
  meant: [cup_1]
- id: b-021
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is the mug behind the bowl?
  about: [mug_1, mug_3]
  answer: noo
  meant: [mug_2]
- id: b-022
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: Is it the orange farther from you?
  about: [orange_2]
  answer: Yes, that one.
  meant: [orange_2]
- id: b-023
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3]
  names_said: false
  question: Is the bottle to the right of the box?
  about: [bottle_2, bottle_3]
  answer: mhm
  meant: [bottle_2, bottle_3]
- id: b-024
  category: box
  candidates: [box_1, box_2]
  names_said: false
  question: Is the box close to the bottle?
  about: [box_1]
  answer: Nah
  meant: [box_2]
- id: b-025
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3]
  names_said: false
  question: Is it the bowl more to your right?
  about: [bowl_3]
  answer: yes, sir
  meant: [bowl_3]
- id: b-026
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: false
  question: Is it the carrot furthest to your left?
  about: [carrot_1]
  answer: no no
  meant: [carrot_2, carrot_3]
- id: b-027
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Is the banana to the right of the cup?
  about: [banana_2]
  answer: Yes.
  meant: [banana_2]
- id: b-028
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: false
  question: Is the apple in front of the bowl?
  about: [apple_2]
  answer: No.
  meant: [apple_1, apple_3]
- id: b-029
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: Is it the cup closest to you?
  about: [cup_1]
  answer: yes it is
  meant: [cup_1]
- id: b-030
  category: mug
  candidates: [mug_1, mug_2]
  names_said: false
  question: Is it the mug closer to you?
  about: [mug_1]
  answer: ya
  meant: [mug_1]
- id: b-031
  category: orange
  candidates: [orange_1, orange_2, orange_3]
  names_said: false
  question: Is it the second orange from your right?
  about: [orange_2]
  answer: no sorry
  meant: [orange_1, orange_3]
- id: b-032
  category: bottle
  candidates: [bottle_1, bottle_2]
  names_said: false
  question: Is it the bottle on your right side of the table?
  about: [bottle_2]
  answer: 'YES'
  meant: [bottle_2]
- id: b-033
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: Is it one of the two boxes on your right?
  about: [box_2, box_3]
  answer: 'no'
  meant: [box_1]
- id: b-034
  category: carrot
  candidates: [carrot_1, carrot_2]
  names_said: false
  question: Is the carrot to the left of the bowl?
  about: [carrot_1]
  answer: nope, it isn't
  meant: [carrot_2]
- id: b-035
  category: banana
  candidates: [banana_1, banana_2, banana_3]
  names_said: false
  question: So it is the banana farther from you, right?
  about: [banana_3]
  answer: yes correct
  meant: [banana_3]
- id: b-036
  category: apple
  candidates: [apple_1, apple_2]
  names_said: false
  question: I will take the apple next to the bowl. Is that right?
  about: [apple_1]
  answer: Yes, please go ahead.
  meant: [apple_1]
- id: b-037
  category: cup
  candidates: [cup_1, cup_2, cup_3, cup_4]
  names_said: false
  question: Is it the cup furthest to your left?
  about: [cup_1]
  answer: 'yes'
  meant: [cup_1]
- id: b-038
  category: mug
  candidates: [mug_1, mug_2, mug_3, mug_4]
  names_said: false
  question: Is the mug to the right of the bowl?
  about: [mug_3, mug_4]
  answer: 'no'
  meant: [mug_1, mug_2]
- id: b-039
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: Is the orange close to the apple?
  about: [orange_2]
  answer: yep yep
  meant: [orange_2]
- id: b-040
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3]
  names_said: false
  question: Is the bottle to the left of the cup?
  about: [bottle_1]
  answer: no its nto
  meant: [bottle_2, bottle_3]
- id: b-041
  category: box
  candidates: [box_1, box_2]
  names_said: false
  question: Is it the box farther from you?
  about: [box_1]
  answer: uh huh
  meant: [box_1]
- id: b-042
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3]
  names_said: false
  question: Is it the bowl closer to you?
  about: [bowl_2]
  answer: no way
  meant: [bowl_1, bowl_3]
- id: b-043
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: false
  question: Is it the second carrot from your left?
  about: [carrot_2]
  answer: yes thats it
  meant: [carrot_2]
- id: b-044
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Just to be sure, do you mean the banana on your right side of the table?
  about: [banana_2]
  answer: yes i do
  meant: [banana_2]
- id: b-045
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: false
  question: Is it the apple furthest to your right?
  about: [apple_3]
  answer: yes exaclty
  meant: [apple_3]
- id: b-046
  category: cup
  candidates: [cup_1, cup_2]
  names_said: false
  question: Is the cup behind the bowl?
  about: [cup_1]
  answer: negative
  meant: [cup_2]
- id: b-047
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is it the mug on your left side of the table?
  about: [mug_1]
  answer: affirmative
  meant: [mug_1]
- id: b-048
  category: bottle
  candidates: [bottle_1, bottle_2]
  names_said: false
  question: So it is the bottle closer to you, right?
  about: [bottle_1]
  answer: yup
  meant: [bottle_1]
- id: b-049
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: Is it the box closest to you?
  about: [box_3]
  answer: nop
  meant: [box_1, box_2]
- id: b-050
  category: bowl
  candidates: [bowl_1, bowl_2]
  names_said: false
  question: Is it the bowl on your right side of the table?
  about: [bowl_2]
  answer: yes, the one on my right
  meant: [bowl_2]
- id: b-051
  category: carrot
  candidates: [carrot_1, carrot_2]
  names_said: false
  question: Is the carrot close to the plate?
  about: [carrot_1]
  answer: yea
  meant: [carrot_1]
- id: b-052
  category: banana
  candidates: [banana_1, banana_2, banana_3]
  names_said: false
  question: Is the banana behind the cup?
  about: [banana_2]
  answer: Yes it is, thank you.
  meant: [banana_2]
- id: b-053
  category: apple
  candidates: [apple_1, apple_2]
  names_said: false
  question: Is it the apple farther from you?
  about: [apple_2]
  answer: no, sorry
  meant: [apple_1]
- id: b-054
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: Is it the cup more to your right?
  about: [cup_3]
  answer: ok yes, thta one
  meant: [cup_3]
- id: b-055
  category: mug
  candidates: [mug_1, mug_2]
  names_said: false
  question: Is the mug to the left of the plate?
  about: [mug_1]
  answer: Yes, that is correct.
  meant: [mug_1]
- id: b-056
  category: orange
  candidates: [orange_1, orange_2, orange_3, orange_4]
  names_said: false
  question: Is it the orange furthest to your left?
  about: [orange_1]
  answer: 'no'
  meant: [orange_2, orange_3, orange_4]
- id: b-057
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3]
  names_said: false
  question: Is it one of the two bottles on your left?
  about: [bottle_1, bottle_2]
  answer: yes one of those
  meant: [bottle_1, bottle_2]
- id: b-058
  category: box
  candidates: [box_1, box_2]
  names_said: false
  question: Is the box in front of the bottle?
  about: [box_2]
  answer: Nope!
  meant: [box_1]
- id: b-059
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: false
  question: I will take the carrot next to the bowl. Is that right?
  about: [carrot_2]
  answer: No.
  meant: [carrot_1, carrot_3]
- id: b-060
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Is it the banana closer to you?
  about: [banana_2]
  answer: yess
  meant: [banana_2]
- id: b-061
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: false
  question: Is it the apple on your left side of the table?
  about: [apple_1]
  answer: no!!
  meant: [apple_2, apple_3]
- id: b-062
  category: cup
  candidates: [cup_1, cup_2]
  names_said: false
  question: Is the cup to the right of the bowl?
  about: [cup_2]
  answer: Yes please.
  meant: [cup_2]
- id: b-063
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is it the second mug from your left?
  about: [mug_2]
  answer: nah
  meant: [mug_1, mug_3]
- id: b-064
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: Is the orange to the left of the bowl?
  about: [orange_1]
  answer: yes yes yes
  meant: [orange_1]
- id: b-065
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3, bottle_4]
  names_said: false
  question: Is it the second bottle from your right?
  about: [bottle_3]
  answer: 'yes'
  meant: [bottle_3]
- id: b-066
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: Is it the box furthest to your left?
  about: [box_1]
  answer: Yes, that's the one.
  meant: [box_1]
- id: b-067
  category: bowl
  candidates: [bowl_1, bowl_2]
  names_said: false
  question: Is it the bowl farther from you?
  about: [bowl_1]
  answer: no it is not
  meant: [bowl_2]
- id: b-068
  category: carrot
  candidates: [carrot_1, carrot_2]
  names_said: false
  question: So it is the carrot on your left side of the table, right?
  about: [carrot_1]
  answer: right, yes
  meant: [carrot_1]
- id: b-069
  category: apple
  candidates: [apple_1, apple_2]
  names_said: false
  question: Is the apple in front of the cup?
  about: [apple_1]
  answer: Y
  meant: [apple_1]
- id: b-070
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: Is it the cup farther from you?
  about: [cup_2]
  answer: n
  meant: [cup_1, cup_3]
- id: b-071
  category: mug
  candidates: [mug_1, mug_2]
  names_said: false
  question: Is it the mug on your right side of the table?
  about: [mug_2]
  answer: Yes, it is the right one.
  meant: [mug_2]
- id: b-072
  category: orange
  candidates: [orange_1, orange_2, orange_3]
  names_said: false
  question: Is it the orange closest to you?
  about: [orange_2]
  answer: Yes, that's correct, thank you very much.
  meant: [orange_2]
- id: b-073
  category: bottle
  candidates: [bottle_1, bottle_2]
  names_said: false
  question: Is the bottle behind the box?
  about: [bottle_1]
  answer: No, it is not.
  meant: [bottle_2]
- id: b-074
  category: box
  candidates: [box_1, box_2]
  names_said: false
  question: I will take the box next to the bottle. Is that right?
  about: [box_1]
  answer: yes go ahead
  meant: [box_1]
- id: b-075
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3]
  names_said: false
  question: Is it one of the two bowls on your right?
  about: [bowl_2, bowl_3]
  answer: 'yes'
  meant: [bowl_2, bowl_3]
- id: b-076
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: false
  question: Is the carrot to the right of the bowl?
  about: [carrot_3]
  answer: no.
  meant: [carrot_1, carrot_2]
- id: b-077
  category: banana
  candidates: [banana_1, banana_2, banana_3, banana_4]
  names_said: false
  question: Is the banana to the left of the bowl?
  about: [banana_1, banana_2]
  answer: 'yes'
  meant: [banana_1, banana_2]
- id: b-078
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: false
  question: Just to be sure, do you mean the apple behind the bowl?
  about: [apple_2]
  answer: Yes I do.
  meant: [apple_2]
- id: b-079
  category: cup
  candidates: [cup_1, cup_2]
  names_said: false
  question: Is it the cup closer to you?
  about: [cup_1]
  answer: Nope, not that one.
  meant: [cup_2]
- id: b-080
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is the mug close to the bottle?
  about: [mug_1]
  answer: yeah it is
  meant: [mug_1]
- id: b-081
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: Is it the orange more to your right?
  about: [orange_2]
  answer: 'no'
  meant: [orange_1]
- id: b-082
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3]
  names_said: false
  question: Is it the bottle furthest to your left?
  about: [bottle_1]
  answer: yes, that one
  meant: [bottle_1]
- id: b-083
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: Is it the second box from your left?
  about: [box_2]
  answer: 'No'
  meant: [box_1, box_3]
- id: b-084
  category: bowl
  candidates: [bowl_1, bowl_2]
  names_said: false
  question: Is the bowl in front of the mug?
  about: [bowl_1]
  answer: yeah, that's right
  meant: [bowl_1]
- id: b-085
  category: carrot
  candidates: [carrot_1, carrot_2]
  names_said: false
  question: Is it the carrot farther from you?
  about: [carrot_2]
  answer: Uh... yes.
  meant: [carrot_2]
- id: b-086
  category: apple
  candidates: [apple_1, apple_2, apple_3, apple_4]
  names_said: false
  question: Is it one of the two apples on your right?
  about: [apple_3, apple_4]
  answer: 'no'
  meant: [apple_1, apple_2]
- id: b-087
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: So it is the cup to the left of the bowl, right?
  about: [cup_1, cup_2]
  answer: 'yes'
  meant: [cup_1, cup_2]
- id: b-088
  category: mug
  candidates: [mug_1, mug_2]
  names_said: false
  question: Is it the mug on your left side of the table?
  about: [mug_1]
  answer: Yes, the left one.
  meant: [mug_1]
- id: b-089
  category: orange
  candidates: [orange_1, orange_2, orange_3]
  names_said: false
  question: Is the orange to the right of the cup?
  about: [orange_2, orange_3]
  answer: nope
  meant: [orange_1]
- id: b-090
  category: bottle
  candidates: [bottle_1, bottle_2]
  names_said: false
  question: Is it the bottle closer to you?
  about: [bottle_2]
  answer: sure
  meant: [bottle_2]
- id: b-091
  category: box
  candidates: [box_1, box_2]
  names_said: false
  question: Is it the box on your left side of the table?
  about: [box_1]
  answer: yes yes, that one
  meant: [box_1]
- id: b-092
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3, carrot_4]
  names_said: false
  question: Is it the second carrot from your left?
  about: [carrot_2]
  answer: yes, of course
  meant: [carrot_2]
- id: b-093
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: Is it the orange on your left side of the table?
  about: [orange_1]
  answer: Certainly.
  meant: [orange_1]
- id: b-094
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: I will take the mug next to the bottle. Is that right?
  about: [mug_3]
  answer: okay
  meant: [mug_3]
- id: b-095
  category: banana
  candidates: [banana_1, banana_2, banana_3]
  names_said: false
  question: Is the banana to the left of the bowl?
  about: [banana_1]
  answer: not the left one
  meant: [banana_2, banana_3]
- id: b-096
  category: apple
  candidates: [apple_1, apple_2]
  names_said: false
  question: Is it the apple on your left side of the table?
  about: [apple_1]
  answer: no, not that one, the other
  meant: [apple_2]
- id: b-097
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: Is it the cup on your left side of the table?
  about: [cup_1]
  answer: the one that isn't on the left
  meant: [cup_2, cup_3]
- id: b-098
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is it the mug furthest to your left?
  about: [mug_1]
  answer: anything but the left one
  meant: [mug_2, mug_3]
- id: b-099
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: Is it the orange closer to you?
  about: [orange_1]
  answer: not the one closer to me
  meant: [orange_2]
- id: b-100
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3]
  names_said: false
  question: Is it the bottle on your right side of the table?
  about: [bottle_3]
  answer: no, the left one
  meant: [bottle_1]
- id: b-101
  category: box
  candidates: [box_1, box_2]
  names_said: false
  question: Is the box to the left of the bottle?
  about: [box_1]
  answer: yes, the right one
  meant: ask_again
- id: b-102
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Is it the banana on your left side of the table?
  about: [banana_1]
  answer: no, the left one
  meant: ask_again
- id: b-103
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: false
  question: Is it the apple on your left side of the table?
  about: [apple_1]
  answer: the left one, no wait, the right one
  meant: [apple_3]
- id: b-104
  category: cup
  candidates: [cup_1, cup_2]
  names_said: false
  question: Is it the cup on your right side of the table?
  about: [cup_2]
  answer: the right one... no, sorry, the left one
  meant: [cup_1]
- id: b-105
  category: mug
  candidates: [mug_1, mug_2]
  names_said: false
  question: Is the mug in front of the bowl?
  about: [mug_1]
  answer: yes... no... I mean... hmm
  meant: ask_again
- id: b-106
  category: orange
  candidates: [orange_1, orange_2, orange_3]
  names_said: false
  question: Is it the second orange from your left?
  about: [orange_2]
  answer: no, not the middle one, the one on the right
  meant: [orange_3]
- id: b-107
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3]
  names_said: false
  question: Is it the second bottle from your left?
  about: [bottle_2]
  answer: not the middle
  meant: [bottle_1, bottle_3]
- id: b-108
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: Is it the box furthest to your right?
  about: [box_3]
  answer: no, not the right one
  meant: [box_1, box_2]
- id: b-109
  category: bowl
  candidates: [bowl_1, bowl_2]
  names_said: false
  question: Is it the bowl farther from you?
  about: [bowl_2]
  answer: no, the closer one
  meant: [bowl_1]
- id: b-110
  category: carrot
  candidates: [carrot_1, carrot_2]
  names_said: false
  question: Is it the carrot closer to you?
  about: [carrot_2]
  answer: no, the far one
  meant: [carrot_1]
- id: b-111
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Is it the banana closer to you?
  about: [banana_1]
  answer: yes, the far one
  meant: ask_again
- id: b-112
  category: apple
  candidates: [apple_1, apple_2]
  names_said: false
  question: Is it the apple farther from you?
  about: [apple_2]
  answer: no, the far one
  meant: ask_again
- id: b-113
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: Is the cup behind the bowl?
  about: [cup_2]
  answer: no, not the one behind the bowl
  meant: [cup_1, cup_3]
- id: b-114
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is the mug to the right of the bowl?
  about: [mug_3]
  answer: not that one
  meant: [mug_1, mug_2]
- id: b-115
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: Is it the orange on your right side of the table?
  about: [orange_2]
  answer: wrong orange
  meant: [orange_1]
- id: b-116
  category: bottle
  candidates: [bottle_1, bottle_2]
  names_said: false
  question: I will take the bottle next to the cup. Is that right?
  about: [bottle_1]
  answer: no, the other one
  meant: [bottle_2]
- id: b-117
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: I will take the box next to the bottle. Is that right?
  about: [box_2]
  answer: no, the other one
  meant: [box_1, box_3]
- id: b-118
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3]
  names_said: false
  question: Is it the bowl on your left side of the table?
  about: [bowl_1]
  answer: absolutely not
  meant: [bowl_2, bowl_3]
- id: b-119
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: false
  question: Is it the carrot closest to you?
  about: [carrot_2]
  answer: I don't think so
  meant: [carrot_1, carrot_3]
- id: b-120
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Is the banana behind the cup?
  about: [banana_1]
  answer: that would be a no
  meant: [banana_2]
- id: b-121
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: false
  question: Is it the apple furthest to your left?
  about: [apple_1]
  answer: no no no, the middle one
  meant: [apple_2]
- id: b-122
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: Is it the cup furthest to your left?
  about: [cup_1]
  answer: no the right one
  meant: [cup_3]
- id: b-123
  category: mug
  candidates: [mug_1, mug_2]
  names_said: false
  question: Just to be sure, do you mean the mug to the left of the bowl?
  about: [mug_1]
  answer: no, I meant the one on the right
  meant: [mug_2]
- id: b-124
  category: orange
  candidates: [orange_1, orange_2, orange_3]
  names_said: false
  question: So it is the orange closer to you, right?
  about: [orange_3]
  answer: no no, not that one
  meant: [orange_1, orange_2]
- id: b-125
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3]
  names_said: false
  question: Is the bottle to the left of the box?
  about: [bottle_1, bottle_2]
  answer: yes, the left one... wait, no, the middle one
  meant: [bottle_2]
- id: b-126
  category: box
  candidates: [box_1, box_2]
  names_said: false
  question: Is the box close to the bottle?
  about: [box_2]
  answer: no wait yes
  meant: [box_2]
- id: b-127
  category: bowl
  candidates: [bowl_1, bowl_2]
  names_said: false
  question: Is the bowl behind the cup?
  about: [bowl_1]
  answer: yes, no, sorry, no
  meant: [bowl_2]
- id: b-128
  category: carrot
  candidates: [carrot_1, carrot_2]
  names_said: false
  question: Is it the carrot on your left side of the table?
  about: [carrot_1]
  answer: Not left. Right.
  meant: [carrot_2]
- id: b-129
  category: banana
  candidates: [banana_1, banana_2, banana_3]
  names_said: false
  question: Is it the second banana from your left?
  about: [banana_2]
  answer: not the second one, the first one
  meant: [banana_1]
- id: b-130
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: false
  question: Is it one of the two apples on your left?
  about: [apple_1, apple_2]
  answer: no, neither of those
  meant: [apple_3]
- id: b-131
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: Is it one of the two cups on your right?
  about: [cup_2, cup_3]
  answer: not those two
  meant: [cup_1]
- id: b-132
  category: mug
  candidates: [mug_1, mug_2]
  names_said: false
  question: Is it the mug on your right side of the table?
  about: [mug_2]
  answer: nope, the other side
  meant: [mug_1]
- id: b-133
  category: orange
  candidates: [orange_1, orange_2, orange_3]
  names_said: false
  question: Is it the orange furthest to your right?
  about: [orange_3]
  answer: no, the left one! not the right
  meant: [orange_1]
- id: b-134
  category: bottle
  candidates: [bottle_1, bottle_2]
  names_said: false
  question: Is it the bottle on your right side of the table?
  about: [bottle_2]
  answer: yes, the left one
  meant: ask_again
- id: b-135
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: Is it the second box from your left?
  about: [box_2]
  answer: yes, the first one
  meant: ask_again
- id: b-136
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3]
  names_said: false
  question: Is it the bowl furthest to your left?
  about: [bowl_1]
  answer: no, the left one
  meant: ask_again
- id: b-137
  category: carrot
  candidates: [carrot_1, carrot_2]
  names_said: false
  question: Is it the carrot closer to you?
  about: [carrot_1]
  answer: no, the near one
  meant: ask_again
- id: b-138
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Is it the banana on your right side of the table?
  about: [banana_2]
  answer: yes the apple
  meant: ask_again
- id: b-139
  category: apple
  candidates: [apple_1, apple_2]
  names_said: false
  question: Is the apple to the left of the bowl?
  about: [apple_1]
  answer: no, the banana
  meant: ask_again
- id: b-140
  category: cup
  candidates: [cup_1, cup_2]
  names_said: false
  question: Is the cup in front of the bowl?
  about: [cup_1]
  answer: I want the mug not the cup
  meant: ask_again
- id: b-141
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is it the mug on your left side of the table?
  about: [mug_1]
  answer: the left one... or maybe the right one, i'm not sure
  meant: ask_again
- id: b-142
  category: box
  candidates: [box_1, box_2]
  names_said: false
  question: Is the box behind the bottle?
  about: [box_2]
  answer: not that box
  meant: [box_1]
- id: b-143
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3]
  names_said: false
  question: Is the bowl to the left of the cup?
  about: [bowl_1]
  answer: no, i dont mean that one
  meant: [bowl_2, bowl_3]
- id: b-144
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: false
  question: Is it the carrot closest to you?
  about: [carrot_1]
  answer: nah, not the closest
  meant: [carrot_2, carrot_3]
- id: b-145
  category: banana
  candidates: [banana_1, banana_2, banana_3]
  names_said: false
  question: Is it the banana furthest from you?
  about: [banana_3]
  answer: not the furthest one
  meant: [banana_1, banana_2]
- id: b-146
  category: apple
  candidates: [apple_1, apple_2]
  names_said: false
  question: I will take the apple next to the bowl. Is that right?
  about: [apple_2]
  answer: no dont take that one
  meant: [apple_1]
- id: b-147
  category: cup
  candidates: [cup_1, cup_2]
  names_said: false
  question: So it is the cup closer to you, right?
  about: [cup_2]
  answer: wrong, the other one
  meant: [cup_1]
- id: b-148
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is the mug close to the bottle?
  about: [mug_2]
  answer: no, the one on the left
  meant: [mug_1]
- id: b-149
  category: orange
  candidates: [orange_1, orange_2, orange_3]
  names_said: false
  question: Is the orange in front of the bowl?
  about: [orange_1]
  answer: no, the rightmost
  meant: [orange_3]
- id: b-150
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3, bottle_4]
  names_said: false
  question: Is it the second bottle from your left?
  about: [bottle_2]
  answer: no, the third one
  meant: [bottle_3]
- id: b-151
  category: box
  candidates: [box_1, box_2, box_3, box_4]
  names_said: false
  question: Is it the box furthest to your left?
  about: [box_1]
  answer: not the left one
  meant: [box_2, box_3, box_4]
- id: b-152
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3, bowl_4]
  names_said: false
  question: Is it one of the two bowls on your left?
  about: [bowl_1, bowl_2]
  answer: no, the other two
  meant: [bowl_3, bowl_4]
- id: b-153
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3, carrot_4]
  names_said: false
  question: Is it the second carrot from your right?
  about: [carrot_3]
  answer: no, second from the left
  meant: [carrot_2]
- id: b-154
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Is it the banana more to your left?
  about: [banana_1]
  answer: no the other
  meant: [banana_2]
- id: b-155
  category: cup
  candidates: [cup_1, cup_2]
  names_said: false
  question: Is the cup to the left of the bowl?
  about: [cup_1]
  answer: Nope, it's the one to the right of the bowl.
  meant: [cup_2]
- id: b-156
  category: mug
  candidates: [mug_1, mug_2]
  names_said: false
  question: Is it the mug farther from you?
  about: [mug_1]
  answer: not the far one, the near one
  meant: [mug_2]
- id: b-157
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: Is it the orange on your left side of the table?
  about: [orange_1]
  answer: left? no. right
  meant: [orange_2]
- id: b-158
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3]
  names_said: false
  question: Is it the bottle on your left side of the table?
  about: [bottle_1]
  answer: the left... no, hm, the middle. yes the middle one
  meant: [bottle_2]
- id: b-159
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: Is it the box on your right side of the table?
  about: [box_3]
  answer: yes... no, actually the middle one
  meant: [box_2]
- id: b-160
  category: bowl
  candidates: [bowl_1, bowl_2]
  names_said: false
  question: Is it the bowl closer to you?
  about: [bowl_1]
  answer: yes, no wait, the far one
  meant: [bowl_2]
- id: b-161
  category: carrot
  candidates: [carrot_1, carrot_2]
  names_said: false
  question: Just to be sure, do you mean the carrot on your right side of the table?
  about: [carrot_2]
  answer: no, no, I said left
  meant: [carrot_1]
- id: b-162
  category: apple
  candidates: [apple_1, apple_2]
  names_said: false
  question: Is the apple to the right of the cup?
  about: [apple_2]
  answer: no, its left of the cup
  meant: [apple_1]
- id: b-163
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: Is it the cup furthest to your right?
  about: [cup_3]
  answer: not the last one
  meant: [cup_1, cup_2]
- id: b-164
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is it the second mug from your right?
  about: [mug_2]
  answer: not the middle one, the one on my left
  meant: [mug_1]
- id: b-165
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: Is it the orange closer to you?
  about: [orange_2]
  answer: no. the other one.
  meant: [orange_1]
- id: b-166
  category: bottle
  candidates: [bottle_1, bottle_2]
  names_said: false
  question: Is the bottle in front of the box?
  about: [bottle_1]
  answer: Not that one. The other bottle.
  meant: [bottle_2]
- id: b-167
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: Is it one of the two boxes on your left?
  about: [box_1, box_2]
  answer: yes, the right one
  meant: ask_again
- id: b-168
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3]
  names_said: false
  question: Is it the bowl furthest to your left?
  about: [bowl_1]
  answer: not left, not middle
  meant: [bowl_3]
- id: b-169
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: false
  question: Is it the carrot on your left side of the table?
  about: [carrot_1]
  answer: no! the one on the right, not the middle
  meant: [carrot_3]
- id: b-170
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Is it the banana farther from you?
  about: [banana_2]
  answer: no, i said the closer one
  meant: [banana_1]
- id: b-171
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: false
  question: So it is the apple to the right of the bowl, right?
  about: [apple_3]
  answer: no, the one on the left of the bowl
  meant: [apple_1, apple_2]
- id: b-172
  category: cup
  candidates: [cup_1, cup_2]
  names_said: false
  question: Is it the cup closer to you?
  about: [cup_1]
  answer: yes closer. no, farther. farther!
  meant: [cup_2]
- id: b-173
  category: mug
  candidates: [mug_1, mug_2]
  names_said: false
  question: Is the mug close to the bowl?
  about: [mug_1]
  answer: no it's the other mug
  meant: [mug_2]
- id: b-174
  category: orange
  candidates: [orange_1, orange_2, orange_3]
  names_said: false
  question: Is the orange to the left of the bowl?
  about: [orange_1]
  answer: not to the left, no
  meant: [orange_2, orange_3]
- id: b-175
  category: bowl
  candidates: [bowl_1, bowl_2]
  names_said: false
  question: Is it the bowl on your left side of the table?
  about: [bowl_1]
  answer: left one? no no no
  meant: [bowl_2]
- id: b-176
  category: carrot
  candidates: [carrot_1, carrot_2]
  names_said: false
  question: I will take the carrot next to the bowl. Is that right?
  about: [carrot_1]
  answer: no not that one!!
  meant: [carrot_2]
- id: b-177
  category: banana
  candidates: [banana_1, banana_2, banana_3]
  names_said: false
  question: Is it one of the two bananas on your right?
  about: [banana_2, banana_3]
  answer: no, the one on the far left
  meant: [banana_1]
- id: b-178
  category: apple
  candidates: [apple_1, apple_2, apple_3, apple_4]
  names_said: false
  question: Is the apple to the left of the bowl?
  about: [apple_1, apple_2]
  answer: no, it's on the right of the bowl
  meant: [apple_3, apple_4]
- id: b-179
  category: cup
  candidates: [cup_1, cup_2, cup_3, cup_4]
  names_said: false
  question: Is it the cup furthest to your right?
  about: [cup_4]
  answer: no, the one just next to it
  meant: [cup_3]
- id: b-180
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is it the second mug from your left?
  about: [mug_2]
  answer: second? no, first
  meant: [mug_1]
- id: b-181
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: Is the orange behind the bowl?
  about: [orange_2]
  answer: yes no
  meant: ask_again
- id: b-182
  category: bottle
  candidates: [bottle_1, bottle_2]
  names_said: false
  question: Is it the bottle farther from you?
  about: [bottle_1]
  answer: no, the one farther away
  meant: ask_again
- id: b-183
  category: box
  candidates: [box_1, box_2]
  names_said: false
  question: Is it the box closer to you?
  about: [box_2]
  answer: yes the nearer one... no, sorry, the other box
  meant: [box_1]
- id: b-184
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3]
  names_said: false
  question: Is it the bowl closest to you?
  about: [bowl_3]
  answer: no, further away
  meant: [bowl_1, bowl_2]
- id: b-185
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: false
  question: Is it the carrot furthest from you?
  about: [carrot_1]
  answer: no, the closer one
  meant: [carrot_2, carrot_3]
- id: b-186
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Is the banana to the left of the bowl?
  about: [banana_1]
  answer: yes, the banana on the right of the bowl
  meant: ask_again
- id: b-187
  category: mug
  candidates: [mug_1, mug_2, mug_3, mug_4]
  names_said: false
  question: Is it the mug furthest to your right?
  about: [mug_4]
  answer: not that one, not the one next to it either
  meant: [mug_1, mug_2]
- id: b-188
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: Is the cup to the right of the bowl?
  about: [cup_2, cup_3]
  answer: yes but not the middle one
  meant: [cup_3]
- id: b-189
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Is the banana to the left of the bowl?
  about: [banana_1]
  answer: the right one
  meant: [banana_2]
- id: b-190
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: false
  question: Is it the apple on your left side of the table?
  about: [apple_1]
  answer: the middle one
  meant: [apple_2]
- id: b-191
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: Is it the second cup from your left?
  about: [cup_2]
  answer: the last one on the right
  meant: [cup_3]
- id: b-192
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is the mug behind the bowl?
  about: [mug_2]
  answer: the first one from the left
  meant: [mug_1]
- id: b-193
  category: orange
  candidates: [orange_1, orange_2, orange_3, orange_4]
  names_said: false
  question: Is it the second orange from your left?
  about: [orange_2]
  answer: third from the left
  meant: [orange_3]
- id: b-194
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3, bottle_4]
  names_said: false
  question: Is it the bottle furthest to your right?
  about: [bottle_4]
  answer: the second from the right
  meant: [bottle_3]
- id: b-195
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: Is it the box closest to you?
  about: [box_1]
  answer: the one on the left
  meant: [box_1]
- id: b-196
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3]
  names_said: false
  question: Is it the bowl closest to you?
  about: [bowl_2]
  answer: the one on the right
  meant: [bowl_3]
- id: b-197
  category: carrot
  candidates: [carrot_1, carrot_2]
  names_said: false
  question: Is it the carrot farther from you?
  about: [carrot_2]
  answer: left one
  meant: [carrot_1]
- id: b-198
  category: banana
  candidates: [banana_1, banana_2, banana_3]
  names_said: true
  question: Is the banana to the left of the bowl?
  about: [banana_1]
  answer: banana two
  meant: [banana_2]
- id: b-199
  category: apple
  candidates: [apple_1, apple_2]
  names_said: true
  question: Is it the apple on your right side of the table?
  about: [apple_2]
  answer: apple one
  meant: [apple_1]
- id: b-200
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: true
  question: Is it the cup closer to you?
  about: [cup_1]
  answer: cup three please
  meant: [cup_3]
- id: b-201
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: true
  question: Is the mug close to the bottle?
  about: [mug_2]
  answer: yes, mug two
  meant: [mug_2]
- id: b-202
  category: orange
  candidates: [orange_1, orange_2]
  names_said: true
  question: Is it the orange farther from you?
  about: [orange_1]
  answer: no, orange two
  meant: [orange_2]
- id: b-203
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3]
  names_said: true
  question: Is it the second bottle from your left?
  about: [bottle_2]
  answer: no, bottle two
  meant: ask_again
- id: b-204
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3]
  names_said: true
  question: Is the bowl in front of the cup?
  about: [bowl_3]
  answer: number 2
  meant: [bowl_2]
- id: b-205
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: true
  question: Is it the carrot on your left side of the table?
  about: [carrot_1]
  answer: carrot 3
  meant: [carrot_3]
- id: b-206
  category: banana
  candidates: [banana_1, banana_2, banana_3, banana_4]
  names_said: true
  question: Is it the banana closest to you?
  about: [banana_2]
  answer: banana four
  meant: [banana_4]
- id: b-207
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: true
  question: Is it one of the two apples on your left?
  about: [apple_1, apple_2]
  answer: apple one
  meant: [apple_1]
- id: b-208
  category: cup
  candidates: [cup_1, cup_2]
  names_said: false
  question: Is the cup to the left of the bowl?
  about: [cup_1]
  answer: I think so
  meant: [cup_1]
- id: b-209
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is it the mug closer to you?
  about: [mug_2]
  answer: probably not
  meant: [mug_1, mug_3]
- id: b-210
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: Is it the orange on your right side of the table?
  about: [orange_2]
  answer: you got it
  meant: [orange_2]
- id: b-211
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3]
  names_said: false
  question: Is the bottle behind the box?
  about: [bottle_3]
  answer: that's the one
  meant: [bottle_3]
- id: b-212
  category: box
  candidates: [box_1, box_2]
  names_said: false
  question: I will take the box next to the bottle. Is that right?
  about: [box_1]
  answer: spot on
  meant: [box_1]
- id: b-213
  category: bowl
  candidates: [bowl_1, bowl_2]
  names_said: false
  question: Is it the bowl closer to you?
  about: [bowl_2]
  answer: I guess so
  meant: [bowl_2]
- id: b-214
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: false
  question: Is it the carrot furthest to your left?
  about: [carrot_1]
  answer: i believe so, yes
  meant: [carrot_1]
- id: b-215
  category: banana
  candidates: [banana_1, banana_2, banana_3]
  names_said: false
  question: So it is the banana on your right side of the table, right?
  about: [banana_3]
  answer: probably
  meant: [banana_3]
- id: b-216
  category: apple
  candidates: [apple_1, apple_2]
  names_said: false
  question: Is the apple close to the cup?
  about: [apple_2]
  answer: most likely yes
  meant: [apple_2]
- id: b-217
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: Is the cup to the right of the bowl?
  about: [cup_3]
  answer: not really
  meant: [cup_1, cup_2]
- id: b-218
  category: mug
  candidates: [mug_1, mug_2]
  names_said: false
  question: Is it the mug farther from you?
  about: [mug_1]
  answer: I dont think so no
  meant: [mug_2]
- id: b-219
  category: orange
  candidates: [orange_1, orange_2, orange_3]
  names_said: false
  question: Is it the second orange from your right?
  about: [orange_2]
  answer: looks like it
  meant: [orange_2]
- id: b-220
  category: bottle
  candidates: [bottle_1, bottle_2]
  names_said: false
  question: Is the bottle to the left of the cup?
  about: [bottle_1]
  answer: bingo
  meant: [bottle_1]
- id: b-221
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: Is it the box furthest to your right?
  about: [box_3]
  answer: that's right
  meant: [box_3]
- id: b-222
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3]
  names_said: false
  question: Is it one of the two bowls on your right?
  about: [bowl_2, bowl_3]
  answer: I suppose, yes
  meant: [bowl_2, bowl_3]
- id: b-223
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Just to be sure, do you mean the banana closer to you?
  about: [banana_1]
  answer: you're right
  meant: [banana_1]
- id: b-224
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: false
  question: Is it the apple closest to you?
  about: [apple_3]
  answer: hmm, I don't believe so
  meant: [apple_1, apple_2]
- id: b-225
  category: cup
  candidates: [cup_1, cup_2]
  names_said: false
  question: Is it the cup on your left side of the table?
  about: [cup_1]
  answer: that's it!
  meant: [cup_1]
- id: b-226
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is the mug behind the bottle?
  about: [mug_1]
  answer: nah, don't think so
  meant: [mug_2, mug_3]
- id: b-227
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: I will take the orange next to the bowl. Is that right?
  about: [orange_2]
  answer: perfect
  meant: [orange_2]
- id: b-228
  category: box
  candidates: [box_1, box_2]
  names_said: false
  question: Is the box behind the bottle?
  about: [box_1]
  answer: hmm, I'd say no
  meant: [box_2]
- id: b-229
  category: bowl
  candidates: [bowl_1, bowl_2]
  names_said: false
  question: So it is the bowl farther from you, right?
  about: [bowl_1]
  answer: Yes, I think that's it
  meant: [bowl_1]
- id: b-230
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: false
  question: Is it the second carrot from your left?
  about: [carrot_2]
  answer: I don't know
  meant: unsure
- id: b-231
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Is the banana in front of the bowl?
  about: [banana_1]
  answer: hmm, hard to tell
  meant: unsure
- id: b-232
  category: apple
  candidates: [apple_1, apple_2]
  names_said: false
  question: Is it the apple closer to you?
  about: [apple_1]
  answer: maybe
  meant: unsure
- id: b-233
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: Is the cup to the left of the bowl?
  about: [cup_1, cup_2]
  answer: not sure
  meant: unsure
- id: b-234
  category: mug
  candidates: [mug_1, mug_2]
  names_said: false
  question: Is it the mug on your right side of the table?
  about: [mug_2]
  answer: idk
  meant: unsure
- id: b-235
  category: orange
  candidates: [orange_1, orange_2, orange_3]
  names_said: false
  question: Is it the orange closest to you?
  about: [orange_2]
  answer: could be, i'm not sure
  meant: unsure
- id: b-236
  category: bottle
  candidates: [bottle_1, bottle_2]
  names_said: false
  question: Is the bottle close to the box?
  about: [bottle_2]
  answer: i cant tell from here
  meant: unsure
- id: b-237
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: Is the box behind the cup?
  about: [box_2]
  answer: hmm
  meant: unsure
- id: b-238
  category: carrot
  candidates: [carrot_1, carrot_2]
  names_said: false
  question: Is the carrot close to the bowl?
  about: [carrot_1]
  answer: dunno
  meant: unsure
- id: b-239
  category: banana
  candidates: [banana_1, banana_2, banana_3]
  names_said: false
  question: Is it the banana furthest to your right?
  about: [banana_3]
  answer: maybe, maybe not
  meant: unsure
- id: b-240
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: false
  question: Is it the apple on your left side of the table?
  about: [apple_1]
  answer: good question
  meant: unsure
- id: b-241
  category: cup
  candidates: [cup_1, cup_2]
  names_said: false
  question: Is it the cup farther from you?
  about: [cup_2]
  answer: I'm not sure, sorry
  meant: unsure
- id: b-242
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is it the second mug from your left?
  about: [mug_2]
  answer: uhhh
  meant: unsure
- id: b-243
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: Is the orange behind the bowl?
  about: [orange_2]
  answer: I can't remember which one I wanted
  meant: unsure
- id: b-244
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3]
  names_said: false
  question: Is it one of the two bottles on your left?
  about: [bottle_1, bottle_2]
  answer: no idea
  meant: unsure
- id: b-245
  category: box
  candidates: [box_1, box_2]
  names_said: false
  question: Is it the box closer to you?
  about: [box_1]
  answer: sorry, what?
  meant: repeat
- id: b-246
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3]
  names_said: false
  question: Is the bowl to the right of the cup?
  about: [bowl_3]
  answer: can you repeat that?
  meant: repeat
- id: b-247
  category: carrot
  candidates: [carrot_1, carrot_2]
  names_said: false
  question: Is it the carrot on your left side of the table?
  about: [carrot_1]
  answer: pardon?
  meant: repeat
- id: b-248
  category: banana
  candidates: [banana_1, banana_2, banana_3]
  names_said: false
  question: Is the banana behind the cup?
  about: [banana_2]
  answer: say that again please
  meant: repeat
- id: b-249
  category: apple
  candidates: [apple_1, apple_2]
  names_said: false
  question: Is the apple in front of the bowl?
  about: [apple_2]
  answer: what did you say?
  meant: repeat
- id: b-250
  category: cup
  candidates: [cup_1, cup_2, cup_3]
  names_said: false
  question: Is it the second cup from your right?
  about: [cup_2]
  answer: come again?
  meant: repeat
- id: b-251
  category: mug
  candidates: [mug_1, mug_2]
  names_said: false
  question: Just to be sure, do you mean the mug to the left of the bowl?
  about: [mug_1]
  answer: Sorry, could you please repeat the question?
  meant: repeat
- id: b-252
  category: orange
  candidates: [orange_1, orange_2, orange_3]
  names_said: false
  question: Is it the orange furthest to your left?
  about: [orange_1]
  answer: huh?
  meant: repeat
- id: b-253
  category: bottle
  candidates: [bottle_1, bottle_2]
  names_said: false
  question: Is it the bottle farther from you?
  about: [bottle_2]
  answer: I didn't catch that
  meant: repeat
- id: b-254
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: Is the box close to the bottle?
  about: [box_1]
  answer: repeat pls
  meant: repeat
- id: b-255
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: false
  question: Is the carrot to the left of the bowl?
  about: [carrot_1]
  answer: sorry, I missed that, again?
  meant: repeat
- id: b-256
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Is it the banana closer to you?
  about: [banana_2]
  answer: what time is it?
  meant: ask_again
- id: b-257
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: false
  question: Is the apple behind the bowl?
  about: [apple_2]
  answer: I'm hungry
  meant: ask_again
- id: b-258
  category: cup
  candidates: [cup_1, cup_2]
  names_said: false
  question: Is the cup to the right of the bowl?
  about: [cup_2]
  answer: nice robot
  meant: ask_again
- id: b-259
  category: mug
  candidates: [mug_1, mug_2, mug_3]
  names_said: false
  question: Is it the mug on your left side of the table?
  about: [mug_1]
  answer: the coffee is cold
  meant: ask_again
- id: b-260
  category: orange
  candidates: [orange_1, orange_2]
  names_said: false
  question: Is it the orange on your left side of the table?
  about: [orange_1]
  answer: wait, my phone is ringing
  meant: ask_again
- id: b-261
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3]
  names_said: false
  question: Is the bottle in front of the cup?
  about: [bottle_3]
  answer: how do you see things?
  meant: ask_again
- id: b-262
  category: box
  candidates: [box_1, box_2]
  names_said: false
  question: Is the box to the left of the bottle?
  about: [box_1]
  answer: Yes, thank you, that would be the one.
  meant: [box_1]
- id: b-263
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3]
  names_said: false
  question: Is it the bowl closest to you?
  about: [bowl_1]
  answer: I'm afraid not.
  meant: [bowl_2, bowl_3]
- id: b-264
  category: carrot
  candidates: [carrot_1, carrot_2]
  names_said: false
  question: Is it the carrot farther from you?
  about: [carrot_1]
  answer: Yes, if you would be so kind.
  meant: [carrot_1]
- id: b-265
  category: banana
  candidates: [banana_1, banana_2, banana_3]
  names_said: false
  question: Is it the second banana from your left?
  about: [banana_2]
  answer: Not quite, I'm sorry.
  meant: [banana_1, banana_3]
- id: b-266
  category: apple
  candidates: [apple_1, apple_2]
  names_said: false
  question: Is the apple in front of the cup?
  about: [apple_1]
  answer: wrong apple
  meant: [apple_2]
- id: b-267
  category: orange
  candidates: [orange_1, orange_2, orange_3]
  names_said: false
  question: Is the orange close to the apple?
  about: [orange_2]
  answer: that's not it
  meant: [orange_1, orange_3]
- id: b-268
  category: bottle
  candidates: [bottle_1, bottle_2]
  names_said: false
  question: I will take the bottle next to the cup. Is that right?
  about: [bottle_2]
  answer: do it
  meant: [bottle_2]
- id: b-269
  category: box
  candidates: [box_1, box_2, box_3]
  names_said: false
  question: Is it one of the two boxes on your right?
  about: [box_2, box_3]
  answer: yes, the one on the far right
  meant: [box_3]
- id: b-270
  category: bowl
  candidates: [bowl_1, bowl_2, bowl_3]
  names_said: false
  question: Is it one of the two bowls on your left?
  about: [bowl_1, bowl_2]
  answer: yes the leftmost one
  meant: [bowl_1]
- id: b-271
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: false
  question: Is it one of the two carrots on your left?
  about: [carrot_1, carrot_2]
  answer: yes, the middle one
  meant: [carrot_2]
- id: b-272
  category: banana
  candidates: [banana_1, banana_2, banana_3, banana_4]
  names_said: false
  question: Is it one of the two bananas on your left?
  about: [banana_1, banana_2]
  answer: yes, the second one
  meant: [banana_2]
- id: b-273
  category: apple
  candidates: [apple_1, apple_2, apple_3, apple_4]
  names_said: false
  question: Is it the apple furthest to your right?
  about: [apple_4]
  answer: no, the second one from the left
  meant: [apple_2]
- id: b-274
  category: cup
  candidates: [cup_1, cup_2, cup_3, cup_4]
  names_said: false
  question: Is it the second cup from your left?
  about: [cup_2]
  answer: no, the last one
  meant: [cup_4]
- id: b-275
  category: mug
  candidates: [mug_1, mug_2, mug_3, mug_4]
  names_said: false
  question: Is the mug to the right of the bowl?
  about: [mug_3, mug_4]
  answer: yes, the one on the far right
  meant: [mug_4]
- id: b-276
  category: orange
  candidates: [orange_1, orange_2, orange_3]
  names_said: false
  question: Is it the orange on your left side of the table?
  about: [orange_1]
  answer: the one in the middle
  meant: [orange_2]
- id: b-277
  category: bottle
  candidates: [bottle_1, bottle_2, bottle_3]
  names_said: false
  question: Is the bottle close to the box?
  about: [bottle_2]
  answer: the right one please
  meant: [bottle_3]
- id: b-278
  category: carrot
  candidates: [carrot_1, carrot_2, carrot_3]
  names_said: false
  question: Is it the carrot furthest to your right?
  about: [carrot_3]
  answer: the left most one
  meant: [carrot_1]
- id: b-279
  category: banana
  candidates: [banana_1, banana_2]
  names_said: false
  question: Is it the second banana from your left?
  about: [banana_2]
  answer: the first one
  meant: [banana_1]
- id: b-280
  category: apple
  candidates: [apple_1, apple_2, apple_3]
  names_said: false
  question: Is the apple behind the bowl?
  about: [apple_2]
  answer: the one on my right
  meant: [apple_3]
