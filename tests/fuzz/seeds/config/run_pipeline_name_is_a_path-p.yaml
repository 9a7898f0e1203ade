name: ../../../x
steps:
  fibres: {tool: sfrc-fibres}
