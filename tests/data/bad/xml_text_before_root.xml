hello
<robot/>
