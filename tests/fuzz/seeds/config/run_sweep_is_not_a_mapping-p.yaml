name: t
parameters: {seed: [1, 2]}
sweep: seed
steps:
  fibres: {tool: sfrc-fibres, with: {seed: "${seed}"}}
