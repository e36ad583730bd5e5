*KEYWORD
*PART
block
         1
*NODE
1,0,0,0
2,1,0,0
3,0,1,0
4,0,0,1
5,1,1,0
*ELEMENT_SOLID
1,1,1,2,3,4,4,4,4,4
       2       1
       2       5       3       3       4       4       4       4
*END
