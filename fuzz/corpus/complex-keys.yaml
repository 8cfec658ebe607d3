? [mixture, flow]
: 1
? {a: b}
: 2
mixture: {? [1]: 2, size_ratio: 1.5}
