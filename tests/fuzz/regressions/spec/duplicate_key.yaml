problem: pendulum
derivatives: codegen
derivatives: fd
