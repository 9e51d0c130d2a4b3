model geometry_syntax;
coord theta: "rad";
space x in 0..1;
kinetic = 1/2*theta_dot^2;
shape bent = rot(theta) * [x, 0] along x;
