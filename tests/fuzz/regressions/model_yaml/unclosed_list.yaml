bodies: [
