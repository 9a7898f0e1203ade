name: t
steps:
  fibres: {tool: sfrc-fibres}
  fibres: {tool: sfrc-fibres, with: {seed: 2}}
