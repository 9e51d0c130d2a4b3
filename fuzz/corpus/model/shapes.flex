model shapes;
coord theta;
let p = rot(theta) * [1, 0];
kinetic = 1/2*dt(p);
potential = p[2] + theta^theta;
output tip = d(p, 2);
