mixture: ~
flow:
segregation: {}
diffusion: []
rheology: ''
