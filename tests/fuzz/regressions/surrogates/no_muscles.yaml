muscles: []
