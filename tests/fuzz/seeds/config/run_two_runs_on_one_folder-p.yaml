name: t
steps:
  pack: {tool: sfrc-pack, with: {particles: 10000, periodic: true}}
