commands: []
