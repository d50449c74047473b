problem: pendulum
#%set
solver.ipopt={print_level: 3, print_level: 5}
