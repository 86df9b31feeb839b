# bag_player: a bag's input topics into the stack, owning /clock (ratatouille_nodes/bag_player.py, docs/bags.md).
# Only what differs from the defaults goes here; defaults: BagPlayerParams in ratatouille_nodes/bag_player.py.
# The bag directory is required: give it as bag:=DIR (the replay command does).
/**:
  ros__parameters: {}
