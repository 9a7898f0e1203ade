name: t
steps:
  pack: {tool: sfrc-pack, with: {particles: 40000, periodic: true}}
