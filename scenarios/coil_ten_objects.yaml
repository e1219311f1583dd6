name: ten objects from COIL-100
description: >
  A whole session on real images: ten COIL-100 objects taught by showing and pointing, three
  views each, then each asked about from a viewpoint it was not taught from.
requires: [../../shared/data/coil100]
turns:
  - say: "this is a toy boat"
    interaction: show
    views: [../../shared/data/coil100/obj003/000.png, ../../shared/data/coil100/obj003/120.png, ../../shared/data/coil100/obj003/240.png]
    expect: {intent: teach, label: toy boat, learned: [toy boat]}
  - say: "ok so this is my pill bottle"
    interaction: show
    views: [../../shared/data/coil100/obj005/000.png, ../../shared/data/coil100/obj005/120.png, ../../shared/data/coil100/obj005/240.png]
    expect: {intent: teach, label: pill bottle, learned: [pill bottle]}
  - say: "look, this is the dental floss"
    interaction: point
    views: [../../shared/data/coil100/obj009/000.png, ../../shared/data/coil100/obj009/120.png, ../../shared/data/coil100/obj009/240.png]
    expect: {intent: teach, label: dental floss, learned: [dental floss]}
  - say: "this one is called lotion"
    interaction: show
    views: [../../shared/data/coil100/obj013/000.png, ../../shared/data/coil100/obj013/120.png, ../../shared/data/coil100/obj013/240.png]
    expect: {intent: teach, label: lotion, learned: [lotion]}
  - say: "this is a toy cat"
    interaction: show
    views: [../../shared/data/coil100/obj017/000.png, ../../shared/data/coil100/obj017/120.png, ../../shared/data/coil100/obj017/240.png]
    expect: {intent: teach, label: toy cat, learned: [toy cat]}
  - say: "um, that's a flower pot"
    interaction: point
    views: [../../shared/data/coil100/obj025/000.png, ../../shared/data/coil100/obj025/120.png, ../../shared/data/coil100/obj025/240.png]
    expect: {intent: teach, label: flower pot, learned: [flower pot]}
  - say: "I'm holding a medicine box"
    interaction: show
    views: [../../shared/data/coil100/obj031/000.png, ../../shared/data/coil100/obj031/120.png, ../../shared/data/coil100/obj031/240.png]
    expect: {intent: teach, label: medicine box, learned: [medicine box]}
  - say: "this is my coffee mug"
    interaction: show
    views: [../../shared/data/coil100/obj045/000.png, ../../shared/data/coil100/obj045/120.png, ../../shared/data/coil100/obj045/240.png]
    expect: {intent: teach, label: coffee mug, learned: [coffee mug]}
  - say: "and this is a teddy bear"
    interaction: show
    views: [../../shared/data/coil100/obj052/000.png, ../../shared/data/coil100/obj052/120.png, ../../shared/data/coil100/obj052/240.png]
    expect: {intent: teach, label: teddy bear, learned: [teddy bear]}
  - say: "this here is a telephone"
    interaction: point
    views: [../../shared/data/coil100/obj060/000.png, ../../shared/data/coil100/obj060/120.png, ../../shared/data/coil100/obj060/240.png]
    expect: {intent: teach, label: telephone, learned: [telephone]}
  - say: "what do you know?"
    expect: {intent: list, reply: "10 objects"}
  - say: "what is this?"
    interaction: show
    view: ../../shared/data/coil100/obj003/060.png
    expect: {intent: query, answer: toy boat}
  - wait: 25
  - say: "and what's this?"
    interaction: show
    view: ../../shared/data/coil100/obj005/060.png
    expect: {intent: query, answer: pill bottle}
  - wait: 25
  - say: "what am I holding?"
    interaction: show
    view: ../../shared/data/coil100/obj009/060.png
    expect: {intent: query, answer: dental floss}
  - wait: 25
  - say: "do you know what this is?"
    interaction: show
    view: ../../shared/data/coil100/obj013/060.png
    expect: {intent: query, answer: lotion}
  - wait: 25
  - say: "what is that?"
    interaction: show
    view: ../../shared/data/coil100/obj017/060.png
    expect: {intent: query, answer: toy cat}
  - wait: 25
  - say: "and this one?"
    interaction: show
    view: ../../shared/data/coil100/obj025/060.png
    expect: {intent: query, answer: flower pot}
  - wait: 25
  - say: "what's this one?"
    interaction: show
    view: ../../shared/data/coil100/obj031/060.png
    expect: {intent: query, answer: medicine box}
  - wait: 25
  - say: "can you tell me what this is?"
    interaction: show
    view: ../../shared/data/coil100/obj045/060.png
    expect: {intent: query, answer: coffee mug}
  - wait: 25
  - say: "what is this thing?"
    interaction: show
    view: ../../shared/data/coil100/obj052/060.png
    expect: {intent: query, answer: teddy bear}
  - wait: 25
  - say: "what do you call this?"
    interaction: show
    view: ../../shared/data/coil100/obj060/060.png
    expect: {intent: query, answer: telephone}
  - wait: 25
  - restart: true
    expect: {knows: [toy boat, pill bottle, dental floss, lotion, toy cat, flower pot, medicine box, coffee mug, teddy bear, telephone]}
  - say: "is this a telephone?"
    view: ../../shared/data/coil100/obj060/300.png
    expect: {intent: verify, answer: telephone, reply: "yes"}
  - say: "forget the toy boat"
    expect: {not_knows: [toy boat], knows: [telephone]}
