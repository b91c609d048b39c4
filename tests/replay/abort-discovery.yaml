# A test-only trial for the referee's replay page of an aborted trial: the
# referee runs it alone, so it ends aborted when discovery times out (1 s).
trial:
  id: box-abort-discovery
  object: config/objects/box.yaml
  metric: NTS
  method: DI
  seed: 42
  hypotheses: 40
  preplanner: primitive
  timeouts: {discovery: 1}
  agents:
    - {id: a1, hand: config/hands/barrett_bh8_280.yaml}
    - {id: a2, hand: config/hands/barrett_bh8_280.yaml}
