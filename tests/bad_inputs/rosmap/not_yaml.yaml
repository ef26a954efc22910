image: [ok.pgm
resolution: 0.05
