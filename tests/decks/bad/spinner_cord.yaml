# Yo-yo cords longer than can be wound on the body (more than one turn).
model: spinner
parameters:
  mass: "503 kg"
  J11: "120 kg m^2"
  J22: "121.08 kg m^2"
  J33: "81.08 kg m^2"
  yoyo: {mass: "3 kg", radius: "0.6 m", length: "4.5 m", t_release: "1 s"}
initial:
  w: [0, 0, "60 rpm"]
