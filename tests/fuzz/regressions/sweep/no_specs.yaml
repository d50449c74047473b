specs: []
