*KEYWORD
$ a comment
*PART
bracket part
         1         1         1
*NODE
$#   nid               x               y               z      tc      rc
       1             0.0             0.0             0.0       0       0
       2             1.0             0.0             0.0
3,0.0,1.0,0.0
       4            1.e0            1.e0            -0.0


*ELEMENT_SHELL
     100       1       1       2       4       3
     101       1       2       5       4       4
102,1,1,2,5
*ELEMENT_SHELL_THICKNESS
     103       1       1       2       5       5
     0.1     0.1     0.1     0.1
*ELEMENT_BEAM
     200       1       1       2
*END
*NODE
       9             9.0             9.0             9.0
