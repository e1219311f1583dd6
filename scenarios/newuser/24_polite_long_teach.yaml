name: a long polite teach with a please and a thank you around the name
requires: [../../../shared/data/coil100]
objects: {piggy bank: [../../../shared/data/coil100/obj030/]}
turns:
  - say: "could you please remember that this is my piggy bank, thank you"
    view: ../../../shared/data/coil100/obj030/000.png
    expect: {knows: [piggy bank], not_knows: [piggy bank thank you, thank you]}
  - say: "thank you robot"
    expect: {learned: []}
