name: t
steps:
  fibres: {tool: sfrc-fibres}
